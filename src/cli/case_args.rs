//! The subject, gait, integrator and objective options shared by the subcommands, generated
//! from the case's quantity definitions (`pelvic_core::quantity::CaseValue`): one option
//! `--{id}` per setting, its help text, unit and default from the definition and from
//! `Case::default()`, so the command line cannot drift from the job files and the FMU.
//! Angles are given in degrees on the command line (the only place where people type them);
//! everything else in SI units.

use clap::{Arg, ArgAction, ArgMatches, Args, Command, FromArgMatches};
use pelvic_core::case::Case;
use pelvic_core::quantity::{CaseValue, Named, Unit};

/// Older spellings of two options, kept so that existing scripts still run.
const ALIASES: [(CaseValue, &str); 2] = [
    (CaseValue::BeltSpeed, "speed"),
    (CaseValue::MaxStep, "step"),
];

/// The switch of the upper body's inertial force (not a number, so not a quantity).
const UPPER_BODY_INERTIA: &str = "upper-body-inertia";

/// Subject, gait, integrator and objective settings shared by the subcommands: a [`Case`].
#[derive(Clone, Debug, Default)]
pub(crate) struct CaseArgs {
    case: Case,
    given: Vec<CaseValue>,
    /// Each setting given, with its index (the angle of a per-angle setting).
    given_entries: Vec<(CaseValue, usize)>,
}

impl CaseArgs {
    /// The case the options describe (the defaults where an option is not given).
    pub(crate) fn case(&self) -> Case {
        self.case.clone()
    }

    /// `base` with every setting given on the command line (and `--upper-body-inertia`)
    /// applied: how a case stored in a file is overridden.
    pub(crate) fn applied_to(&self, base: &Case) -> Case {
        let mut c = base.clone();
        for &(q, j) in &self.given_entries {
            c.set(q, j, self.case.get(q, j));
        }
        if self.case.upper_body_inertia {
            c.upper_body_inertia = true;
        }
        c
    }

    /// Whether any case option was given.
    pub(crate) fn any_given(&self) -> bool {
        !self.given_entries.is_empty() || self.case.upper_body_inertia
    }

    /// Whether the option of setting `q` was given on the command line.
    pub(crate) fn given(&self, q: CaseValue) -> bool {
        self.given.contains(&q)
    }
}

/// Whether the command line gives this setting in degrees.
fn in_degrees(q: CaseValue) -> bool {
    q.quantity().unit == Unit::Rad
}

/// Whether the setting is a whole number.
fn is_whole(q: CaseValue) -> bool {
    matches!(q, CaseValue::Harmonics | CaseValue::TunnelExponent)
}

/// A default as people read it: at most 10 decimals, no trailing zeros (60, not 59.99999999999999).
fn shown(v: f64) -> String {
    let s = format!("{v:.10}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    s.to_string()
}

/// The flag of a setting named `name`: `stride_time` → `stride-time`.
fn flag(name: &str) -> String {
    name.replace('_', "-")
}

impl Args for CaseArgs {
    fn augment_args(mut cmd: Command) -> Command {
        let defaults = Case::default();
        for (q, j) in Case::entries() {
            let name = Named::Case(q, j).name();
            let def = q.quantity();
            let default = defaults.get(q, j);
            let (unit, default) = if in_degrees(q) {
                ("deg".to_string(), shown(default.to_degrees()))
            } else {
                (def.unit.symbol().to_string(), shown(default))
            };
            let unit = if unit.is_empty() {
                String::new()
            } else {
                format!(", {unit}")
            };
            let mut arg = Arg::new(name.clone())
                .long(flag(&name))
                .value_name(if is_whole(q) { "N" } else { "VALUE" })
                .value_parser(clap::value_parser!(f64))
                .help(format!(
                    "{} ({}{unit}; default {default})",
                    def.description, def.symbol
                ));
            for (aq, alias) in ALIASES {
                if aq == q {
                    arg = arg.visible_alias(alias);
                }
            }
            cmd = cmd.arg(arg);
        }
        cmd.arg(
            Arg::new(UPPER_BODY_INERTIA)
                .long(UPPER_BODY_INERTIA)
                .action(ArgAction::SetTrue)
                .help(
                    "Add the upper body's inertial force at the pelvis COM (default: weight only)",
                ),
        )
    }

    fn augment_args_for_update(cmd: Command) -> Command {
        Self::augment_args(cmd)
    }
}

impl FromArgMatches for CaseArgs {
    fn from_arg_matches(m: &ArgMatches) -> Result<Self, clap::Error> {
        let mut a = CaseArgs::default();
        a.update_from_arg_matches(m)?;
        Ok(a)
    }

    fn update_from_arg_matches(&mut self, m: &ArgMatches) -> Result<(), clap::Error> {
        for (q, j) in Case::entries() {
            let name = Named::Case(q, j).name();
            if let Some(&v) = m.get_one::<f64>(&name) {
                if is_whole(q) && v.fract() != 0.0 {
                    return Err(clap::Error::raw(
                        clap::error::ErrorKind::ValueValidation,
                        format!("--{} must be a whole number (got {v})\n", flag(&name)),
                    ));
                }
                let si = if in_degrees(q) { v.to_radians() } else { v };
                self.case.set(q, j, si);
                self.given.push(q);
                self.given_entries.push((q, j));
            }
        }
        if m.get_flag(UPPER_BODY_INERTIA) {
            self.case.upper_body_inertia = true;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::Parser;

    #[derive(Parser)]
    struct Cli {
        #[command(flatten)]
        case: CaseArgs,
    }

    #[test]
    fn no_option_is_the_default_case() {
        let c = Cli::try_parse_from(["x"]).unwrap();
        assert_eq!(c.case.case(), Case::default());
        assert!(!c.case.given(CaseValue::StrideTime));
        let c = Cli::try_parse_from(["x", "--stride-time", "1.2"]).unwrap();
        assert!(c.case.given(CaseValue::StrideTime) && !c.case.given(CaseValue::BeltSpeed));
    }

    #[test]
    fn every_setting_has_its_option_in_its_unit() {
        let c = Cli::try_parse_from([
            "x",
            "--mass",
            "80",
            "--speed",
            "0.9",
            "--max-step",
            "0.001",
            "--divergence-limit",
            "45",
            "--width-theta",
            "0.5",
            "--exponent-phi",
            "4",
            "--upper-body-inertia",
        ])
        .unwrap()
        .case
        .case();
        assert_eq!(c.mass_kg, 80.0);
        assert_eq!(c.belt_speed_m_s, 0.9);
        assert_eq!(c.max_step_s, 0.001);
        assert_eq!(c.divergence_limit_rad, 45f64.to_radians());
        assert_eq!(c.tunnel_width_rad[1], 0.5f64.to_radians());
        assert_eq!(c.tunnel_exponent[2], 4);
        assert!(c.upper_body_inertia);
        assert!(Cli::try_parse_from(["x", "--harmonics", "5.5"]).is_err());
        assert!(Cli::try_parse_from(["x", "--step", "0.002"]).is_ok());
        assert_eq!(shown(60f64.to_radians().to_degrees()), "60");
        assert_eq!(shown(0.0072), "0.0072");
    }
}
