//! The one ordered variable table of the FMU.
//!
//! Everything the outside world sees of a variable comes from [`variables()`]: its name, value
//! reference, type, causality, variability, initial, unit, display unit, description, start,
//! min, max, nominal and how it is read and written ([`Access`]). The get/set dispatch of the C
//! ABI, `modelDescription.xml` (with its ModelStructure indices) and the instantiation token
//! (GUID) are all derived from this table, so they cannot drift apart.
//!
//! Value references are the 0-based positions in the table (one namespace for every type); the
//! ModelStructure index of a variable is its position + 1. The vocabulary (types, causality,
//! …) is the glue's ([`fmi_glue::variables`]); the rows are built in [`crate::table`].

pub use crate::outputs::OutputId;
pub use crate::params::{preset_design, ParamId, Params};
use crate::rods::{self, PerCount};
pub use fmi_glue::variables::{
    Causality, EnumType, Family, Initial, SetValue, VarType, Variability,
};
use pelvic_core::model::device::{Design, DEFAULT_RODS};
use pelvic_core::quantity::{CaseValue, ABILITY};

/// One row of this FMU's variable table.
pub type Variable = fmi_glue::Variable<Access>;

/// Number of rods of the default FMU's device (the paper's six); an FMU of another count
/// (`fmu_build --rods n`) has [`n_rods`] rods.
pub const N_RODS: usize = DEFAULT_RODS;
/// Number of design values of the default FMU: 10 per rod (the paper's 9 and the damper) + f_g.
pub const N_DESIGN: usize = pelvic_core::quantity::VALUES_PER_ROD * N_RODS + 1;

/// Number of rods of the device described now ([`crate::rods::count`]).
pub fn n_rods() -> usize {
    rods::count()
}

/// Number of design values of the device described now: 10 per rod + f_g.
pub fn n_design() -> usize {
    pelvic_core::quantity::VALUES_PER_ROD * n_rods() + 1
}
/// Number of real inputs.
pub const N_INPUTS: usize = 4;

/// Largest subject mass accepted by [`Subject::from_mass_height`] (kg); sets the declared
/// maximum of `device.f_g` (the subject's body weight is checked at initialization).
pub(crate) const MAX_SUBJECT_MASS_KG: f64 = CaseValue::Mass.quantity().admissible.upper;
/// Largest |component| of the external stance-hip torque input (N·m): fifty times a healthy
/// stance hip's peak torque of the heaviest subject.
pub(crate) const MAX_INPUT_HIP_TORQUE_NM: f64 = 10_000.0;
/// Largest |value| of the extra support force input (N): ten times the heaviest subject's
/// body weight at the FMU's gravity.
pub(crate) const MAX_INPUT_SUPPORT_FORCE_N: f64 = 10.0 * MAX_SUBJECT_MASS_KG * GRAVITY_M_S2;
/// Gravity of the FMU's model (m/s²), `Options::default()`.
pub(crate) const GRAVITY_M_S2: f64 = 9.81;

/// The names of the three pelvis angles, as used in variable names.
pub const ANGLE_NAMES: [&str; 3] = pelvic_core::quantity::ANGLE_IDS;
pub(crate) const AXES: [&str; 3] = ["x", "y", "z"];

/// `PelvicAssist.Preset` of the device described now: [`PRESET`] for six rods, else its
/// items with the count in their descriptions.
pub fn preset_enum() -> &'static EnumType {
    static OTHER: PerCount<&'static EnumType> = PerCount::new();
    let n = n_rods();
    if n == DEFAULT_RODS {
        return &PRESET;
    }
    OTHER.get(|| {
        let items: Vec<fmi_glue::variables::EnumItem> = vec![
            (
                "table2",
                0,
                Box::leak(
                    format!(
                        "the paper's Table 2 optimum (no pelvic ability, f_g = 675.6 N) cut to \
                         its first {n} rods{}",
                        if n > DEFAULT_RODS {
                            " and padded with inactive ones (k = 0, m = 0)"
                        } else {
                            ""
                        }
                    )
                    .into_boxed_str(),
                ),
            ),
            (
                "none",
                1,
                Box::leak(
                    format!("no device: {n} inactive rods (k = 0, m = 0) and f_g = 0")
                        .into_boxed_str(),
                ),
            ),
        ];
        // One per count at most (12), for the life of the library.
        Box::leak(Box::new(EnumType {
            name: PRESET.name,
            items: Box::leak(items.into_boxed_slice()),
        }))
    })
}

/// `PelvicAssist.Preset`: the built-in design presets (of six rods; [`preset_enum`]).
pub static PRESET: EnumType = EnumType {
    name: "PelvicAssist.Preset",
    items: &[
        (
            "table2",
            0,
            "the paper's Table 2 optimum (no pelvic ability, f_g = 675.6 N)",
        ),
        (
            "none",
            1,
            "no device: six inactive rods (k = 0, m = 0) and f_g = 0",
        ),
    ],
};

/// `PelvicAssist.Side`: which leg is in stance.
pub static SIDE: EnumType = EnumType {
    name: "PelvicAssist.Side",
    items: &[
        ("right", 1, "right leg in stance (cycle phase in [0, 0.5))"),
        ("left", 2, "left leg in stance (cycle phase in [0.5, 1))"),
    ],
};

/// How a variable is read and written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Access {
    /// The communication time.
    Time,
    /// A parameter kept in [`Params`].
    Param(ParamId),
    /// Input number k (0..[`N_INPUTS`]).
    Input(usize),
    /// An output computed by the simulator.
    Output(OutputId),
    /// A local variable of Model Exchange.
    Local(LocalId),
}

/// A local variable of Model Exchange: a state derivative that is no output, or an event
/// indicator.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LocalId {
    /// d(objective.value)/dt: the objective's integrand (1/s).
    ObjectiveRate,
    /// Event indicator: divergence limit − |angle j| (rad).
    AngleMargin(usize),
    /// Event indicator: spring length of rod i (0-based) − 1 mm (m).
    LengthMargin(usize),
}

/// The variable table of the device described now ([`crate::rods::count`] rods), in
/// ModelVariables order.
pub fn variables() -> &'static [Variable] {
    static TABLES: PerCount<Vec<Variable>> = PerCount::new();
    TABLES.get(|| crate::table::build(n_rods()))
}

/// The variable with value reference `vr`.
pub fn by_vr(vr: u32) -> Option<&'static Variable> {
    variables().get(vr as usize)
}

/// FMU start values (variable name → value, SI units) that make an FMU run the case of
/// `design` at pelvic ability `ability`: every design parameter, `device.f_g` and
/// `subject.ability`. With fmpy: `simulate_fmu(fmu, start_values=json.load(open(file)))`.
pub fn design_start_values(
    design: &Design,
    ability: f64,
) -> std::collections::BTreeMap<String, f64> {
    let mut m = design.structured_values();
    m.insert(ABILITY.structured_name(), ability);
    m
}

/// The variable named `name`.
pub fn by_name(name: &str) -> Option<&'static Variable> {
    variables().iter().find(|v| v.name == name)
}

#[cfg(test)]
mod tests {
    use super::*;
    use pelvic_core::quantity::DesignValue;
    use pelvic_core::quantity::RodValue;

    #[test]
    fn table_is_consistent() {
        let vars = variables();
        for (i, v) in vars.iter().enumerate() {
            assert_eq!(v.value_reference as usize, i);
            assert_eq!(v.index(), i + 1);
            if let Some(s) = v.start {
                v.check_value(s).unwrap();
            }
        }
        let names: std::collections::HashSet<_> = vars.iter().map(|v| &v.name).collect();
        assert_eq!(names.len(), vars.len(), "names are unique");
        let params = vars
            .iter()
            .filter(|v| matches!(v.access, Access::Param(ParamId::Design(_))))
            .count();
        assert_eq!(params, 61);
        // The first version's variables keep their value references: the dampers, then the
        // gait coefficients, are appended after them.
        let first_damper = by_name("device.rod[1].c").unwrap().value_reference as usize;
        assert!(vars[first_damper..first_damper + N_RODS]
            .iter()
            .all(|v| v.name.starts_with("device.rod[") && v.name.ends_with("].c")));
        assert!(vars[..first_damper]
            .iter()
            .all(|v| !v.name.ends_with("].c") && !v.name.starts_with("gait.series.")));
        // Then the gait coefficients, then the locals of Model Exchange.
        let tail = &vars[first_damper + N_RODS..];
        let series = tail
            .iter()
            .take_while(|v| v.name.starts_with("gait.series."))
            .count();
        assert!(series > 0);
        assert!(tail[series..]
            .iter()
            .all(|v| v.causality == Causality::Local));
        assert_eq!(by_name("device.rod[6].c").unwrap().start, Some(0.0));
        assert_eq!(
            by_name("device.f_g").unwrap().start,
            Some(675.6),
            "start values reproduce Table 2"
        );
        assert_eq!(by_name("device.rod[3].x_o").unwrap().start, Some(-0.68));
        assert_eq!(
            by_name("device.rod[1].x_o_m"),
            None,
            "structured FMI names derived from the quantity id, not the JSON keys"
        );
        for u in crate::description::unit_definitions() {
            assert!(vars.iter().any(|v| v.unit == Some(u.name)));
        }
    }

    #[test]
    fn tunable_flags_follow_the_device() {
        for rv in RodValue::ALL {
            let v = by_name(&DesignValue::Rod(1, rv).structured_name()).unwrap();
            assert_eq!(v.variability == Variability::Tunable, rv.quantity().tunable);
        }
        assert_eq!(
            by_name("device.f_g").unwrap().variability,
            Variability::Tunable
        );
        assert_eq!(
            by_name("subject.mass").unwrap().variability,
            Variability::Fixed
        );
    }

    #[test]
    fn preset_fills_only_values_not_set() {
        let mut p = Params::default();
        p.set(ParamId::Design(4), 42.0);
        p.set(ParamId::Preset, 1.0);
        let none = Design::none().to_vec();
        assert_eq!(p.design[4], 42.0);
        assert_eq!(p.design[0], none[0]);
        assert_eq!(p.design[N_DESIGN - 1], 0.0);
        p.set(ParamId::Preset, 0.0);
        assert_eq!(p.design, {
            let mut t = Design::table2().to_vec();
            t[4] = 42.0;
            t
        });
    }
}
