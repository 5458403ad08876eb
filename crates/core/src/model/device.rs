//! The passive device (MODEL.md §4): n rods in the pelvis' transverse plane, each with a point
//! mass and a linear spring to an anchor fixed in the treadmill frame, plus the body-weight
//! support f_g. The design vector has 9 values per rod and f_g last (9n + 1 = 55 for n = 6).

use crate::model::error::ModelError;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Number of rods of the paper's device.
pub const DEFAULT_RODS: usize = 6;

/// Minimum distance √(x_o² + y_o²) of an anchor from the vertical axis through the mean pelvis
/// COM (m): the pelvis half-width; a keep-out, not a sign constraint (MODEL.md §4).
pub const KEEP_OUT_RADIUS_M: f64 = 0.166;

/// Description of one per-rod parameter (Table 1).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParamInfo {
    /// Short name (`beta`, `x_o`, …); the full name is `rod{i}.{name}`.
    pub name: &'static str,
    /// SI unit.
    pub unit: &'static str,
    /// Lower bound (unit).
    pub lower: f64,
    /// Upper bound (unit).
    pub upper: f64,
    /// What it is.
    pub description: &'static str,
    /// Whether a fitted device could change it while in use (a spring pretension screw, a
    /// sliding mass): these are `tunable` FMU parameters; the rest are fixed by construction.
    pub tunable: bool,
}

/// The nine per-rod parameters in design-vector order, with the bounds of Table 1.
pub const ROD_PARAMS: [ParamInfo; 9] = [
    ParamInfo { name: "beta", unit: "rad", lower: -PI, upper: PI, description: "rod direction in the pelvis transverse plane, u = (cos β, sin β, 0) in P", tunable: false },
    ParamInfo { name: "x_o", unit: "m", lower: -1.5, upper: 1.5, description: "spring anchor X in the treadmill frame (+ right); √(x_o² + y_o²) ≥ 0.166 m", tunable: true },
    ParamInfo { name: "y_o", unit: "m", lower: -1.5, upper: 1.5, description: "spring anchor Y in the treadmill frame (+ forward); √(x_o² + y_o²) ≥ 0.166 m", tunable: true },
    ParamInfo { name: "z_o", unit: "m", lower: -0.8, upper: 1.5, description: "spring anchor Z in the treadmill frame (+ up, 0 = mean pelvis COM height)", tunable: true },
    ParamInfo { name: "k", unit: "N/m", lower: 0.0, upper: 150.0, description: "spring stiffness", tunable: false },
    ParamInfo { name: "delta", unit: "m", lower: -0.35, upper: 0.35, description: "initial stretch δ: unstretched length L0 = L* − δ, L* the length at the start in the reference pose", tunable: true },
    ParamInfo { name: "m", unit: "kg", lower: 0.0, upper: 1.5, description: "point mass on the rod", tunable: false },
    ParamInfo { name: "d_m", unit: "m", lower: 0.166, upper: 1.0, description: "distance of the point mass from the pelvis COM along the rod", tunable: true },
    ParamInfo { name: "d_s", unit: "m", lower: 0.166, upper: 1.0, description: "distance of the spring attachment from the pelvis COM along the rod", tunable: false },
];

/// Body-weight support f_g: upward force at the pelvis COM (N), bounds [0, BW].
pub const F_G_INFO: ParamInfo = ParamInfo {
    name: "f_g",
    unit: "N",
    lower: 0.0,
    upper: f64::NAN, // body weight: depends on the subject, see [`Design::bounds`]
    description: "body-weight support, a vertical upward force at the pelvis COM",
    tunable: true,
};

/// One rod of the device (SI units, names as in MODEL.md §4).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Rod {
    /// Rod direction β (rad) in the pelvis transverse plane.
    pub beta_rad: f64,
    /// Anchor X (m), treadmill frame.
    pub x_o_m: f64,
    /// Anchor Y (m), treadmill frame.
    pub y_o_m: f64,
    /// Anchor Z (m), treadmill frame.
    pub z_o_m: f64,
    /// Spring stiffness (N/m).
    pub k_n_per_m: f64,
    /// Initial stretch δ (m); negative = initially compressed.
    pub delta_m: f64,
    /// Point mass (kg).
    pub m_kg: f64,
    /// Point-mass distance from the COM along the rod (m).
    pub d_m_m: f64,
    /// Spring-attachment distance from the COM along the rod (m).
    pub d_s_m: f64,
}

impl Rod {
    fn to_array(self) -> [f64; 9] {
        [
            self.beta_rad,
            self.x_o_m,
            self.y_o_m,
            self.z_o_m,
            self.k_n_per_m,
            self.delta_m,
            self.m_kg,
            self.d_m_m,
            self.d_s_m,
        ]
    }
    fn from_array(a: &[f64]) -> Rod {
        Rod {
            beta_rad: a[0],
            x_o_m: a[1],
            y_o_m: a[2],
            z_o_m: a[3],
            k_n_per_m: a[4],
            delta_m: a[5],
            m_kg: a[6],
            d_m_m: a[7],
            d_s_m: a[8],
        }
    }
    /// A rod that does nothing: no spring, no mass (anchor on the keep-out circle).
    pub fn inactive() -> Rod {
        Rod {
            beta_rad: 0.0,
            x_o_m: 1.0,
            y_o_m: 0.0,
            z_o_m: 0.0,
            k_n_per_m: 0.0,
            delta_m: 0.0,
            m_kg: 0.0,
            d_m_m: 0.5,
            d_s_m: 0.5,
        }
    }
}

/// A device design: the rods and the body-weight support.
///
/// As JSON: `{"f_g_N": 675.6, "rods": [{"beta_rad": …, "x_o_m": …, …}, …]}`; every key carries
/// its unit.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Design {
    /// The rods, in order (rod 1 first).
    pub rods: Vec<Rod>,
    /// Body-weight support f_g (N), upward at the pelvis COM.
    #[serde(rename = "f_g_N")]
    pub f_g_n: f64,
}

/// The paper's Table 2 rows (β, x_o, y_o, z_o, k, δ, m, d_m, d_s) for rods 1..6.
const TABLE2: [[f64; 9]; 6] = [
    [-1.22, 0.35, -0.94, 0.05, 110.96, -0.32, 1.50, 1.00, 0.98],
    [-0.95, 0.51, -0.63, 0.05, 120.63, 0.35, 1.50, 1.00, 0.80],
    [2.26, -0.68, 0.67, 0.38, 110.46, 0.35, 0.01, 0.35, 0.91],
    [-1.73, -0.14, -0.38, -0.01, 143.44, 0.35, 1.50, 1.00, 0.36],
    [1.08, 1.36, 0.62, 0.25, 122.90, 0.16, 1.22, 1.00, 1.00],
    [-2.85, -1.04, -0.27, 0.06, 150.00, -0.10, 1.16, 1.00, 0.97],
];

/// Names of the built-in presets.
pub const PRESETS: [&str; 2] = ["table2", "none"];

impl Design {
    /// The paper's Table 2 optimum (no pelvic ability, f_g = 675.6 N = 98 % BW).
    pub fn table2() -> Design {
        Design {
            rods: TABLE2.iter().map(|r| Rod::from_array(r)).collect(),
            f_g_n: 675.6,
        }
    }

    /// No device: six inactive rods and no body-weight support.
    pub fn none() -> Design {
        Design {
            rods: vec![Rod::inactive(); DEFAULT_RODS],
            f_g_n: 0.0,
        }
    }

    /// A named preset (`table2`, `none`).
    pub fn preset(name: &str) -> Option<Design> {
        match name {
            "table2" => Some(Self::table2()),
            "none" => Some(Self::none()),
            _ => None,
        }
    }

    /// Number of design values, 9 per rod + f_g.
    pub fn len_for(rods: usize) -> usize {
        9 * rods + 1
    }

    /// Full parameter name of design-vector entry `index` for `rods` rods (`rod1.beta`, …, `f_g`).
    pub fn param_name(index: usize, rods: usize) -> String {
        if index == 9 * rods {
            F_G_INFO.name.to_string()
        } else {
            format!("rod{}.{}", index / 9 + 1, ROD_PARAMS[index % 9].name)
        }
    }

    /// Description of design-vector entry `index` (f_g's upper bound is `body_weight_n`).
    pub fn param_info(index: usize, rods: usize, body_weight_n: f64) -> ParamInfo {
        if index == 9 * rods {
            ParamInfo {
                upper: body_weight_n,
                ..F_G_INFO
            }
        } else {
            ROD_PARAMS[index % 9]
        }
    }

    /// Flat design vector: rod 1's nine values, …, rod n's, then f_g.
    pub fn to_vec(&self) -> Vec<f64> {
        let mut v: Vec<f64> = self.rods.iter().flat_map(|r| r.to_array()).collect();
        v.push(self.f_g_n);
        v
    }

    /// From a flat vector of 9n + 1 values.
    pub fn from_slice(v: &[f64]) -> Result<Design, ModelError> {
        if v.len() < 10 || (v.len() - 1) % 9 != 0 {
            return Err(ModelError::WrongLength {
                expected: Self::len_for(DEFAULT_RODS),
                got: v.len(),
            });
        }
        let n = (v.len() - 1) / 9;
        Ok(Design {
            rods: (0..n)
                .map(|i| Rod::from_array(&v[9 * i..9 * i + 9]))
                .collect(),
            f_g_n: v[9 * n],
        })
    }

    /// Lower and upper bounds of every design value (f_g up to `body_weight_n`).
    pub fn bounds(rods: usize, body_weight_n: f64) -> (Vec<f64>, Vec<f64>) {
        (0..Self::len_for(rods))
            .map(|i| {
                let p = Self::param_info(i, rods, body_weight_n);
                (p.lower, p.upper)
            })
            .unzip()
    }

    /// Check every value is finite, inside its bounds, and every anchor outside the keep-out.
    /// The error names the first offending value.
    pub fn validate(&self, body_weight_n: f64) -> Result<(), ModelError> {
        if self.rods.is_empty() {
            return Err(ModelError::WrongLength {
                expected: Self::len_for(DEFAULT_RODS),
                got: 1,
            });
        }
        let n = self.rods.len();
        for (i, v) in self.to_vec().into_iter().enumerate() {
            let name = Self::param_name(i, n);
            if !v.is_finite() {
                return Err(ModelError::NotFinite { name, value: v });
            }
            let p = Self::param_info(i, n, body_weight_n);
            if v < p.lower || v > p.upper {
                return Err(ModelError::OutOfBounds {
                    name,
                    value: v,
                    lower: p.lower,
                    upper: p.upper,
                    unit: p.unit,
                });
            }
        }
        for (i, r) in self.rods.iter().enumerate() {
            let radius_m = r.x_o_m.hypot(r.y_o_m);
            if radius_m < KEEP_OUT_RADIUS_M {
                return Err(ModelError::KeepOut {
                    rod: i + 1,
                    radius_m,
                    keep_out_m: KEEP_OUT_RADIUS_M,
                });
            }
        }
        Ok(())
    }

    /// The same design with every anchor inside the keep-out moved radially onto its circle
    /// (an anchor on the axis goes to (0.166, 0) m). Other values are unchanged.
    pub fn pushed_out_of_keep_out(&self) -> Design {
        let mut d = self.clone();
        for r in &mut d.rods {
            let rad = r.x_o_m.hypot(r.y_o_m);
            if rad < KEEP_OUT_RADIUS_M {
                if rad < 1e-12 {
                    r.x_o_m = KEEP_OUT_RADIUS_M;
                    r.y_o_m = 0.0;
                } else {
                    // Scale slightly past the circle so rounding cannot leave it inside.
                    let s = KEEP_OUT_RADIUS_M * (1.0 + 1e-12) / rad;
                    r.x_o_m *= s;
                    r.y_o_m *= s;
                }
            }
        }
        d
    }

    /// Left↔right mirror (X → −X): β → π − β (wrapped to [−π, π]), x_o → −x_o.
    pub fn mirrored(&self) -> Design {
        let mut d = self.clone();
        for r in &mut d.rods {
            let mut b = PI - r.beta_rad;
            if b > PI {
                b -= 2.0 * PI;
            }
            r.beta_rad = b;
            r.x_o_m = -r.x_o_m;
        }
        d
    }

    /// Read a design from JSON text (see the type's documentation for the format).
    pub fn from_json(text: &str) -> Result<Design, String> {
        serde_json::from_str(text).map_err(|e| format!("design JSON: {e}"))
    }

    /// A preset name (`table2`, `none`) or a JSON file: a design object, or any object with a
    /// `design` field holding one (such as an optimizer result).
    pub fn load(spec: &str) -> Result<Design, String> {
        if let Some(d) = Self::preset(spec) {
            return Ok(d);
        }
        let text = std::fs::read_to_string(spec).map_err(|e| {
            format!(
                "`{spec}` is neither a preset ({}) nor a readable file: {e}",
                PRESETS.join(", ")
            )
        })?;
        let value: serde_json::Value =
            serde_json::from_str(&text).map_err(|e| format!("{spec}: not JSON: {e}"))?;
        let inner = value.get("design").cloned().unwrap_or(value);
        serde_json::from_value(inner).map_err(|e| format!("{spec}: not a design: {e}"))
    }

    /// The design as pretty JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("a design always serializes")
    }
}
