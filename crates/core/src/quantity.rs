//! One definition per quantity.
//!
//! Every design value and every case setting is defined here once: its identifier, its unit,
//! the range a user may simulate (admissible), the optimizer's search box where it is a design
//! value, and what it is. Every name people and programs see derives from that definition by
//! one rule, never by translating one spelling into another:
//!
//! | where | rule | example |
//! |---|---|---|
//! | JSON key (designs, cases, jobs) | `{id}_{unit key}` | `x_o_m`, `k_n_per_m`, `f_g_N`, `stride_time_s` |
//! | pin / error message | `rod{i}.{id}`, or `{id}` | `rod3.x_o`, `f_g` |
//! | structured name (co-simulation variables, start values) | `{group}.{id}`, rods `device.rod[{i}].{id}` | `device.rod[3].x_o`, `gait.stride_time` |
//! | command-line flag | `--{id}` with `_` → `-` | `--stride-time` |
//! | report row | `{symbol} ({unit})` | `x_o (m)` |
//!
//! Values are SI inside (radians, metres, seconds); degrees appear only where people read
//! (reports, the command line's divergence limit).

use std::f64::consts::PI;
use std::fmt;

/// An SI unit, with the spelling used in JSON keys and its symbol.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Unit {
    /// radian
    Rad,
    /// metre
    M,
    /// newton per metre (spring stiffness)
    NPerM,
    /// newton second per metre (damping coefficient)
    NSPerM,
    /// kilogram
    Kg,
    /// newton
    N,
    /// second
    S,
    /// metre per second
    MPerS,
    /// metre per second squared
    MPerS2,
    /// no unit (a fraction, a count, a switch)
    One,
}

impl Unit {
    /// The symbol people read and unit attributes use (`N/m`, `m/s2`; "" for [`Unit::One`]).
    pub const fn symbol(self) -> &'static str {
        match self {
            Unit::Rad => "rad",
            Unit::M => "m",
            Unit::NPerM => "N/m",
            Unit::NSPerM => "N.s/m",
            Unit::Kg => "kg",
            Unit::N => "N",
            Unit::S => "s",
            Unit::MPerS => "m/s",
            Unit::MPerS2 => "m/s2",
            Unit::One => "",
        }
    }

    /// The suffix of JSON keys (`x_o_m`, `k_n_per_m`, `f_g_N`; none for [`Unit::One`]).
    pub const fn key_suffix(self) -> &'static str {
        match self {
            Unit::Rad => "_rad",
            Unit::M => "_m",
            Unit::NPerM => "_n_per_m",
            Unit::NSPerM => "_n_s_per_m",
            Unit::Kg => "_kg",
            Unit::N => "_N",
            Unit::S => "_s",
            Unit::MPerS => "_m_s",
            Unit::MPerS2 => "_m_s2",
            Unit::One => "",
        }
    }
}

/// A closed interval [lower, upper] in the quantity's unit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Range {
    /// Lower end (unit of the quantity).
    pub lower: f64,
    /// Upper end (unit of the quantity).
    pub upper: f64,
}

impl Range {
    /// [lower, upper].
    pub const fn new(lower: f64, upper: f64) -> Range {
        Range { lower, upper }
    }

    /// Whether `v` lies in the interval (NaN never does).
    pub fn contains(&self, v: f64) -> bool {
        v >= self.lower && v <= self.upper
    }
}

impl fmt::Display for Range {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "[{}, {}]", self.lower, self.upper)
    }
}

/// The definition of one quantity.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Quantity {
    /// Identifier: every name derives from it (see the module documentation).
    pub id: &'static str,
    /// How people write it in reports (β, x_o, …).
    pub symbol: &'static str,
    /// SI unit.
    pub unit: Unit,
    /// The values a run accepts (unit of the quantity).
    pub admissible: Range,
    /// The optimizer's search box (Table 1) for design values; `None` for settings that are
    /// not searched.
    pub search: Option<Range>,
    /// The group of its structured name (`device`, `subject`, `gait`, `objective`, `solver`).
    pub group: &'static str,
    /// Whether a fitted device or a running experiment may change it (a `tunable`
    /// parameter); the rest are fixed by construction.
    pub tunable: bool,
    /// What it is.
    pub description: &'static str,
}

impl Quantity {
    /// The JSON key: `{id}{unit suffix}` (`x_o_m`).
    pub fn json_key(&self) -> String {
        format!("{}{}", self.id, self.unit.key_suffix())
    }

    /// The command-line flag without dashes: `stride-time`.
    pub fn flag(&self) -> String {
        self.id.replace('_', "-")
    }

    /// The structured name of a quantity outside the rods: `{group}.{id}`.
    pub fn structured_name(&self) -> String {
        format!("{}.{}", self.group, self.id)
    }

    /// The report row label: `x_o (m)`, or the symbol alone without a unit.
    pub fn label(&self) -> String {
        match self.unit {
            Unit::One => self.symbol.to_string(),
            u => format!("{} ({})", self.symbol, u.symbol()),
        }
    }
}

/// Minimum distance √(x_o² + y_o²) of an anchor from the vertical axis through the mean pelvis
/// COM (m): the pelvis half-width; a keep-out, not a sign constraint (docs/MODEL.md §4).
pub const KEEP_OUT_RADIUS_M: f64 = 0.166;

/// The ten values of one rod, in design-vector order: the paper's nine (docs/MODEL.md §4, Table 1)
/// and the damper coefficient c (docs/MODEL.md §9.1), last.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum RodValue {
    /// Rod direction β in the pelvis transverse plane (rad).
    Beta,
    /// Spring anchor X in the treadmill frame (m).
    XO,
    /// Spring anchor Y in the treadmill frame (m).
    YO,
    /// Spring anchor Z in the treadmill frame (m).
    ZO,
    /// Spring stiffness k (N/m).
    K,
    /// Initial stretch δ (m).
    Delta,
    /// Point mass m (kg).
    M,
    /// Distance of the point mass from the pelvis COM along the rod (m).
    DM,
    /// Distance of the spring attachment from the pelvis COM along the rod (m).
    DS,
    /// Damper coefficient c of the viscous damper in parallel with the spring (N·s/m).
    C,
}

/// Values per rod in the design vector (the paper's nine and the damper coefficient).
pub const VALUES_PER_ROD: usize = 10;

/// A design value: the optimizer searches `search` (Table 1), a run accepts `admissible` (a
/// physically meaningful device, wider: a stiffer spring than Table 1's simulates fine), in
/// the `device` group.
#[allow(clippy::too_many_arguments)]
const fn design(
    id: &'static str,
    symbol: &'static str,
    unit: Unit,
    search: (f64, f64),
    admissible: (f64, f64),
    tunable: bool,
    description: &'static str,
) -> Quantity {
    Quantity {
        search: Some(Range::new(search.0, search.1)),
        tunable,
        ..setting(
            id,
            symbol,
            unit,
            admissible.0,
            admissible.1,
            "device",
            description,
        )
    }
}

// Admissible ranges: anchors within a 5 m room around the treadmill (±3 m vertically), springs up
// to 10 kN/m (with the pelvis' ≈ 0.1 kg·m² on a 1 m lever, ω ≈ 316 rad/s: the default 7.2 ms RK4
// step still resolves it, h·ω < 2.8), pretension up to ±2 m, masses up to 20 kg, rods up to 2 m.
// Dampers (docs/MODEL.md §9.1): up to 200 N·s/m, of the order of critical damping for one of the
// stiffest springs on a 0.2 m lever; admissible = search box.
const ROD_QUANTITIES: [Quantity; VALUES_PER_ROD] = [
    design("beta", "β", Unit::Rad, (-PI, PI), (-PI, PI), false, "rod direction in the pelvis transverse plane, u = (cos β, sin β, 0) in P"),
    design("x_o", "x_o", Unit::M, (-1.5, 1.5), (-5.0, 5.0), true, "spring anchor X in the treadmill frame (+ right); √(x_o² + y_o²) ≥ 0.166 m"),
    design("y_o", "y_o", Unit::M, (-1.5, 1.5), (-5.0, 5.0), true, "spring anchor Y in the treadmill frame (+ forward); √(x_o² + y_o²) ≥ 0.166 m"),
    design("z_o", "z_o", Unit::M, (-0.8, 1.5), (-3.0, 3.0), true, "spring anchor Z in the treadmill frame (+ up, 0 = mean pelvis COM height)"),
    design("k", "k", Unit::NPerM, (0.0, 150.0), (0.0, 10_000.0), false, "spring stiffness"),
    design("delta", "δ", Unit::M, (-0.35, 0.35), (-2.0, 2.0), true, "initial stretch δ: unstretched length L0 = L* − δ, L* the length at the start in the reference pose"),
    design("m", "m", Unit::Kg, (0.0, 1.5), (0.0, 20.0), false, "point mass on the rod"),
    design("d_m", "d_m", Unit::M, (0.166, 1.0), (0.0, 2.0), true, "distance of the point mass from the pelvis COM along the rod"),
    design("d_s", "d_s", Unit::M, (0.166, 1.0), (0.0, 2.0), false, "distance of the spring attachment from the pelvis COM along the rod"),
    design("c", "c", Unit::NSPerM, (0.0, 200.0), (0.0, 200.0), true, "damper coefficient of a linear viscous damper in parallel with the spring: axial force c·dL/dt (0 = no damper, the paper's device)"),
];

impl RodValue {
    /// The ten values in design-vector order.
    pub const ALL: [RodValue; VALUES_PER_ROD] = [
        RodValue::Beta,
        RodValue::XO,
        RodValue::YO,
        RodValue::ZO,
        RodValue::K,
        RodValue::Delta,
        RodValue::M,
        RodValue::DM,
        RodValue::DS,
        RodValue::C,
    ];

    /// The paper's nine values (docs/MODEL.md §4), without the damper.
    pub const PAPER: [RodValue; 9] = [
        RodValue::Beta,
        RodValue::XO,
        RodValue::YO,
        RodValue::ZO,
        RodValue::K,
        RodValue::Delta,
        RodValue::M,
        RodValue::DM,
        RodValue::DS,
    ];

    /// Position within a rod's ten values.
    pub const fn index(self) -> usize {
        self as usize
    }

    /// Its definition.
    pub const fn quantity(self) -> &'static Quantity {
        &ROD_QUANTITIES[self as usize]
    }

    /// The value with identifier `id` (`x_o`).
    pub fn from_id(id: &str) -> Option<RodValue> {
        Self::ALL.into_iter().find(|v| v.quantity().id == id)
    }
}

/// The body-weight support f_g: an upward force at the pelvis COM (N). Its search box and
/// admissible range end at the subject's body weight, so they are given by
/// [`DesignValue::search`] and [`DesignValue::admissible`] for a body weight.
pub const SUPPORT_FORCE: Quantity = Quantity {
    id: "f_g",
    symbol: "f_g",
    unit: Unit::N,
    admissible: Range::new(0.0, f64::INFINITY),
    search: Some(Range::new(0.0, f64::INFINITY)),
    group: "device",
    tunable: true,
    description: "body-weight support, a vertical upward force at the pelvis COM",
};

/// One entry of the design vector: a value of rod `i` (1-based in names, 0-based here) or the
/// support force, which comes last.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum DesignValue {
    /// Value `.1` of rod `.0` (0-based).
    Rod(usize, RodValue),
    /// The body-weight support f_g.
    SupportForce,
}

impl DesignValue {
    /// The entry at position `index` of the design vector of a device with `rods` rods
    /// (`None` past its end).
    pub fn at(index: usize, rods: usize) -> Option<DesignValue> {
        if index < VALUES_PER_ROD * rods {
            Some(DesignValue::Rod(
                index / VALUES_PER_ROD,
                RodValue::ALL[index % VALUES_PER_ROD],
            ))
        } else if index == VALUES_PER_ROD * rods {
            Some(DesignValue::SupportForce)
        } else {
            None
        }
    }

    /// Every entry of a device with `rods` rods, in design-vector order.
    pub fn all(rods: usize) -> impl Iterator<Item = DesignValue> {
        (0..=VALUES_PER_ROD * rods).filter_map(move |i| DesignValue::at(i, rods))
    }

    /// Position in the design vector of a device with `rods` rods.
    pub fn index(self, rods: usize) -> usize {
        match self {
            DesignValue::Rod(r, v) => VALUES_PER_ROD * r + v.index(),
            DesignValue::SupportForce => VALUES_PER_ROD * rods,
        }
    }

    /// Its definition.
    pub fn quantity(self) -> &'static Quantity {
        match self {
            DesignValue::Rod(_, v) => v.quantity(),
            DesignValue::SupportForce => &SUPPORT_FORCE,
        }
    }

    /// The name of pins and error messages: `rod3.x_o`, `f_g`.
    pub fn name(self) -> String {
        match self {
            DesignValue::Rod(r, v) => format!("rod{}.{}", r + 1, v.quantity().id),
            DesignValue::SupportForce => SUPPORT_FORCE.id.to_string(),
        }
    }

    /// The structured name: `device.rod[3].x_o`, `device.f_g`.
    pub fn structured_name(self) -> String {
        match self {
            DesignValue::Rod(r, v) => format!("device.rod[{}].{}", r + 1, v.quantity().id),
            DesignValue::SupportForce => SUPPORT_FORCE.structured_name(),
        }
    }

    /// The entry named `name` (`rod3.x_o`, `f_g`) of a device with `rods` rods.
    pub fn parse(name: &str, rods: usize) -> Option<DesignValue> {
        if name == SUPPORT_FORCE.id {
            return Some(DesignValue::SupportForce);
        }
        let (rod, id) = name.strip_prefix("rod")?.split_once('.')?;
        let r: usize = rod.parse().ok()?;
        (1..=rods)
            .contains(&r)
            .then_some(())
            .and(RodValue::from_id(id))
            .map(|v| DesignValue::Rod(r - 1, v))
    }

    /// The optimizer's search box (Table 1; f_g up to the body weight `body_weight_n`, N).
    pub fn search(self, body_weight_n: f64) -> Range {
        match self {
            DesignValue::Rod(_, v) => v.quantity().search.unwrap_or(v.quantity().admissible),
            DesignValue::SupportForce => Range::new(0.0, body_weight_n),
        }
    }

    /// The values a run accepts (f_g up to the body weight `body_weight_n`, N).
    pub fn admissible(self, body_weight_n: f64) -> Range {
        match self {
            DesignValue::Rod(_, v) => v.quantity().admissible,
            DesignValue::SupportForce => Range::new(0.0, body_weight_n),
        }
    }
}

impl fmt::Display for DesignValue {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.name())
    }
}

/// The settings of a [`crate::case::Case`] that are numbers with a unit and a range.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum CaseValue {
    /// Body mass M (kg).
    Mass,
    /// Body height H (m).
    Height,
    /// Treadmill belt speed v (m/s).
    BeltSpeed,
    /// Stride time T (s).
    StrideTime,
    /// Fourier harmonics of the prescribed gait signals.
    Harmonics,
    /// Gravitational acceleration g (m/s²).
    Gravity,
    /// Largest RK4 step (s).
    MaxStep,
    /// Divergence limit on |ψ|, |θ|, |φ| (rad).
    DivergenceLimit,
    /// Tunnel half-width d_j of the objective (rad), j = 0, 1, 2 for ψ, θ, φ.
    TunnelWidth,
    /// Tunnel exponent n_j of the objective.
    TunnelExponent,
}

const fn setting(
    id: &'static str,
    symbol: &'static str,
    unit: Unit,
    lower: f64,
    upper: f64,
    group: &'static str,
    description: &'static str,
) -> Quantity {
    Quantity {
        id,
        symbol,
        unit,
        admissible: Range::new(lower, upper),
        search: None,
        group,
        tunable: false,
        description,
    }
}

const CASE_QUANTITIES: [Quantity; 10] = [
    setting("mass", "M", Unit::Kg, 10.0, 300.0, "subject", "body mass M (segment masses scale with it, Winter 2009)"),
    setting("height", "H", Unit::M, 0.8, 2.5, "subject", "body height H (segment lengths scale with it)"),
    setting("belt_speed", "v", Unit::MPerS, 0.0, 3.0, "gait", "treadmill belt speed v (the belt surface moves towards −Y)"),
    setting("stride_time", "T", Unit::S, 0.4, 4.0, "gait", "stride time T (one gait cycle; right stance for the first half)"),
    setting("harmonics", "harmonics", Unit::One, 1.0, 24.0, "gait", "Fourier harmonics of every prescribed gait signal (8 ≈ a 6 Hz low-pass at T = 1.44 s)"),
    setting("gravity", "g", Unit::MPerS2, 0.0, 30.0, "subject", "gravitational acceleration g, along −Z"),
    setting("max_step", "h_max", Unit::S, 1e-6, 0.1, "solver", "largest step of the fixed-step RK4 integrator; every interval between stance switches and requested times is cut into equal steps no longer than this"),
    setting("divergence_limit", "limit", Unit::Rad, 1.0 * PI / 180.0, 85.0 * PI / 180.0, "solver", "the run stops as diverged when |ψ|, |θ| or |φ| exceeds this"),
    setting("width", "d", Unit::Rad, 1e-6, 1.0, "objective", "tunnel half-width d in the objective ∫ Σ ((q − q_d)/d)^n dt"),
    setting("exponent", "n", Unit::One, 1.0, 12.0, "objective", "tunnel exponent n in the objective (|x|^n)"),
];

impl CaseValue {
    /// Every setting.
    pub const ALL: [CaseValue; 10] = [
        CaseValue::Mass,
        CaseValue::Height,
        CaseValue::BeltSpeed,
        CaseValue::StrideTime,
        CaseValue::Harmonics,
        CaseValue::Gravity,
        CaseValue::MaxStep,
        CaseValue::DivergenceLimit,
        CaseValue::TunnelWidth,
        CaseValue::TunnelExponent,
    ];

    /// Its definition.
    pub const fn quantity(self) -> &'static Quantity {
        &CASE_QUANTITIES[self as usize]
    }
}

/// How long a run is and how much work it may do: not the model's, the run's own settings,
/// bounded so that no request can ask for unbounded time or memory.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum RunValue {
    /// Gait cycles simulated (a simulation, or an evaluation of the objective).
    Cycles,
    /// Evaluations of the objective, over all restarts of the optimizer.
    Evaluations,
    /// Population size λ of the optimizer's first run.
    Population,
    /// Initial step size of the optimizer, a fraction of each box width.
    InitialSigma,
    /// Gait cycles of the stability check of an optimum.
    StabilityCycles,
    /// Scale of the study's evaluation budget (1 = 100 000 per case).
    Budget,
    /// Monte Carlo samples of the study's sensitivity analysis.
    MonteCarloSamples,
    /// The stable objective's margin ρ_max on the Floquet radius.
    RhoMax,
    /// Seeds of the study's damped stable-objective job (its spread over seeds).
    StableSeeds,
    /// Rods of the device an optimization searches (a job's `rods`, `optimize --rods`).
    Rods,
    /// The optimizer's search step (s): the largest RK4 step of the candidates it resolves.
    SearchStep,
}

const RUN_QUANTITIES: [Quantity; 11] = [
    setting("cycles", "cycles", Unit::One, 1.0, 1000.0, "run", "gait cycles simulated (1000 cycles ≈ 24 min of walking: a recorded run of that length holds about 200 000 rows)"),
    setting("evaluations", "evaluations", Unit::One, 1.0, 1e8, "run", "evaluations of the objective over all restarts (1e8 ≈ 8 h of one-cycle runs on one core)"),
    setting("population", "λ", Unit::One, 2.0, 10_000.0, "run", "population size of the optimizer's first run (default 4 + ⌊3 ln n⌋)"),
    setting("initial_sigma", "σ0", Unit::One, 1e-12, 1.0, "run", "initial step size of the optimizer, a fraction of each box width"),
    setting("stability_cycles", "stability cycles", Unit::One, 1.0, 1000.0, "run", "gait cycles of the stability check of an optimum"),
    setting("budget", "budget", Unit::One, 1e-4, 100.0, "run", "scale of the study's evaluation budget (1 = 100 000 evaluations per case)"),
    setting("monte_carlo", "samples", Unit::One, 0.0, 100_000.0, "run", "Monte Carlo samples of the study's sensitivity analysis"),
    setting("rho_max", "ρ_max", Unit::One, 1e-3, 1.0, "run", "the stable objective's margin on the Floquet radius: a periodic gait with ρ ≤ ρ_max beats every gait with ρ > ρ_max (default 0.8)"),
    setting("stable_seeds", "seeds", Unit::One, 1.0, 100.0, "run", "seeds the study runs its damped stable-objective job with, one job each (default 1; the report shows their spread)"),
    setting("rods", "n", Unit::One, 1.0, crate::model::device::MAX_RODS as f64, "run", "rods of the device an optimization searches, each in Table 1's box: the start design's first n rods, padded with inactive ones (default the start design's own count; the paper's is 6)"),
    setting("search_step", "h_search", Unit::S, 1e-6, 0.1, "run", "largest RK4 step of the optimizer's search, for each candidate it resolves (h_search·|λ|_bound ≤ 2; the others at the case's step), not below the case's step; the optimum is scored again at the case's step (default: the case's step)"),
];

impl RunValue {
    /// Its definition.
    pub const fn quantity(self) -> &'static Quantity {
        &RUN_QUANTITIES[self as usize]
    }
}

/// The most integrator steps one simulation may take (≈ 20 min of CPU at 1 µs a step).
pub const MAX_RUN_STEPS: f64 = 1e9;
/// The most integrator steps one optimization may take (≈ a day of CPU on one core).
pub const MAX_JOB_STEPS: f64 = 1e11;
/// The most rows a recorded trajectory may hold (≈ 1 GB of outputs).
pub const MAX_RECORDED_ROWS: f64 = 2e6;
/// Memory budget of a recorded trajectory held in memory (bytes): 5e8 (500 MB, a round number
/// because the refusal prints it as `5e8`). The optimum's one recorded cycle (its springs and
/// dampers) has one row per RK4 step, so a job whose cycle would need more is refused before
/// any work, naming this budget.
pub const RECORD_BUDGET_BYTES: f64 = 5e8;

/// The pelvis angles in the order of q = (ψ, θ, φ): identifiers used in every name
/// (`psi`, `theta`, `phi`).
pub const ANGLE_IDS: [&str; 3] = ["psi", "theta", "phi"];

/// The pelvic ability a ∈ [0, 1]: the patient produces a·τ_d of the healthy hip torque.
pub const ABILITY: Quantity = Quantity {
    id: "ability",
    symbol: "a",
    unit: Unit::One,
    admissible: Range::new(0.0, 1.0),
    search: None,
    group: "subject",
    tunable: true,
    description: "pelvic ability a: the patient produces a·τ_d of the healthy stance-hip torque τ_d (0 = none, 1 = healthy)",
};

/// Which quantity a value error is about, with its place (the rod, the angle): errors carry
/// this, and every name of the quantity (pin, structured name) derives from it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Named {
    /// A design value.
    Design(DesignValue),
    /// A case setting (angle `.1` for the tunnel's, else 0).
    Case(CaseValue, usize),
    /// The pelvic ability.
    Ability,
    /// A setting of the run.
    Run(RunValue),
}

impl Named {
    /// The definition.
    pub fn quantity(self) -> &'static Quantity {
        match self {
            Named::Design(v) => v.quantity(),
            Named::Case(q, _) => q.quantity(),
            Named::Ability => &ABILITY,
            Named::Run(r) => r.quantity(),
        }
    }

    /// The name of pins, job files and messages: `rod3.k`, `f_g`, `stride_time`, `width_psi`.
    pub fn name(self) -> String {
        match self {
            Named::Design(v) => v.name(),
            Named::Case(q @ (CaseValue::TunnelWidth | CaseValue::TunnelExponent), j) => {
                format!("{}_{}", q.quantity().id, ANGLE_IDS[j])
            }
            Named::Case(q, _) => q.quantity().id.to_string(),
            Named::Ability => ABILITY.id.to_string(),
            Named::Run(r) => r.quantity().id.to_string(),
        }
    }

    /// The structured name: `device.rod[3].k`, `gait.stride_time`, `objective.width_psi`.
    pub fn structured_name(self) -> String {
        match self {
            Named::Design(v) => v.structured_name(),
            other => format!("{}.{}", other.quantity().group, other.name()),
        }
    }
}

impl fmt::Display for Named {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.name())
    }
}

/// Largest |value| of a gait reference angle (pelvis rotations ψ_d, θ_d, φ_d and the leg
/// angles; rad): π, half a turn either way. A larger angle is not a gait (a trial in degrees
/// read as radians, a typing error).
pub const REFERENCE_ANGLE_BOUND_RAD: f64 = std::f64::consts::PI;

/// Largest |value| of a gait reference COM excursion about its mean (m): 1 m (walking moves
/// the pelvis COM by centimetres).
pub const REFERENCE_COM_BOUND_M: f64 = 1.0;

/// The bound B of the gait reference signal `signal` (its name in the coefficient file:
/// `*_m` a COM excursion, else an angle in rad): every value of the signal lies in [−B, B].
pub fn reference_signal_bound(signal: &str) -> f64 {
    if signal.ends_with("_m") {
        REFERENCE_COM_BOUND_M
    } else {
        REFERENCE_ANGLE_BOUND_RAD
    }
}

/// The range of one Fourier coefficient of a signal bounded by `bound` (its unit): the mean
/// a0 lies in [−B, B] and a harmonic's a_k, b_k in [−2B, 2B] (|a_k| = |2∫ y cos 2πks ds| ≤ 2B),
/// so every coefficient of a bounded signal is admissible and no coefficient is unbounded.
pub fn reference_coefficient_range(bound: f64, mean: bool) -> Range {
    let b = if mean { bound } else { 2.0 * bound };
    Range::new(-b, b)
}

/// Whether `v` is a finite value in `range` (the quantity's unit), as a typed error naming the
/// quantity otherwise.
pub fn check(what: Named, range: Range, v: f64) -> Result<(), crate::model::ModelError> {
    use crate::model::ModelError;
    if !v.is_finite() {
        return Err(ModelError::NotFinite {
            name: what.name(),
            value: v,
        });
    }
    if !range.contains(v) {
        return Err(ModelError::OutOfBounds {
            quantity: what,
            value: v,
            lower: range.lower,
            upper: range.upper,
        });
    }
    Ok(())
}

/// [`check_admissible`] of a count (cycles, evaluations, samples): whether `n` lies in the
/// quantity's admissible range.
pub fn check_count(what: Named, n: u64) -> Result<(), crate::model::ModelError> {
    check_admissible(what, n as f64)
}

/// [`check`] against the quantity's admissible range.
pub fn check_admissible(what: Named, v: f64) -> Result<(), crate::model::ModelError> {
    check(what, what.quantity().admissible, v)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_derive_from_one_identifier() {
        let v = DesignValue::Rod(2, RodValue::XO);
        assert_eq!(v.name(), "rod3.x_o");
        assert_eq!(v.structured_name(), "device.rod[3].x_o");
        assert_eq!(v.quantity().json_key(), "x_o_m");
        assert_eq!(DesignValue::parse("rod3.x_o", 6), Some(v));
        assert_eq!(DesignValue::parse("rod7.x_o", 6), None);
        assert_eq!(DesignValue::parse("rod0.x_o", 6), None);
        assert_eq!(DesignValue::parse("rod1.anchor_x", 6), None);
        assert_eq!(SUPPORT_FORCE.json_key(), "f_g_N");
        assert_eq!(RodValue::K.quantity().json_key(), "k_n_per_m");
        assert_eq!(CaseValue::StrideTime.quantity().flag(), "stride-time");
        assert_eq!(
            CaseValue::StrideTime.quantity().structured_name(),
            "gait.stride_time"
        );
    }

    #[test]
    fn the_search_box_is_table_1_inside_a_wider_admissible_range() {
        for v in RodValue::ALL {
            let q = v.quantity();
            let s = q.search.unwrap();
            assert!(
                q.admissible.lower <= s.lower && s.upper <= q.admissible.upper,
                "{}",
                q.id
            );
        }
        assert_eq!(RodValue::K.quantity().search.unwrap().upper, 150.0);
        assert!(RodValue::K.quantity().admissible.contains(200.0));
    }

    #[test]
    fn design_vector_positions_round_trip() {
        for (i, v) in DesignValue::all(6).enumerate() {
            assert_eq!(v.index(6), i);
            assert_eq!(DesignValue::at(i, 6), Some(v));
            assert_eq!(DesignValue::parse(&v.name(), 6), Some(v));
        }
        assert_eq!(DesignValue::all(6).count(), 61);
        assert_eq!(DesignValue::at(61, 6), None);
        let c = DesignValue::Rod(2, RodValue::C);
        assert_eq!(c.name(), "rod3.c");
        assert_eq!(c.structured_name(), "device.rod[3].c");
        assert_eq!(c.quantity().json_key(), "c_n_s_per_m");
        assert_eq!(c.quantity().label(), "c (N.s/m)");
        assert_eq!(c.search(686.7), Range::new(0.0, 200.0));
    }
}
