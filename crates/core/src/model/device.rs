//! The passive device (docs/MODEL.md §4): n rods in the pelvis' transverse plane, each with a point
//! mass and a linear spring to an anchor fixed in the treadmill frame, plus the body-weight
//! support f_g, and optionally a viscous damper per rod (docs/MODEL.md §9.1). The design vector has
//! 10 values per rod (the paper's nine, then the damper coefficient c) and f_g last
//! (10n + 1 = 61 for n = 6); a damper-free search pins every c at 0, leaving the paper's 9n + 1.

use crate::json;
use crate::model::error::ModelError;
use crate::quantity::{self, DesignValue, Named, RodValue, SUPPORT_FORCE, VALUES_PER_ROD};
use serde::de::{self, MapAccess, Visitor};
use serde::ser::SerializeMap;
use serde::{Deserialize, Deserializer, Serialize, Serializer};
use std::f64::consts::PI;

/// Number of rods of the paper's device.
pub const DEFAULT_RODS: usize = 6;

/// The most rods a device may have: a computational bound (each rod costs a spring force per
/// right-hand side), twice the paper's six.
pub const MAX_RODS: usize = 12;

pub use crate::quantity::KEEP_OUT_RADIUS_M;

/// Why a design could not be loaded by [`Design::load`].
#[derive(Debug, thiserror::Error)]
pub enum DesignFileError {
    /// Neither a preset nor a readable file.
    #[error("`{spec}` is neither a preset (table2, none) nor a readable file: {source}")]
    Unreadable {
        /// What was asked for.
        spec: String,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The file is not a strict JSON object (not JSON, not an object, a key given twice).
    #[error("{path}: {source}")]
    NotJson {
        /// The file.
        path: String,
        /// What is wrong.
        source: json::JsonError,
    },
    /// A design object beside a nested `design` (which one would be meant?).
    #[error("{path}: a design object and a `design` key in one file (`{key}` beside `design`): give one or the other")]
    MixedForms {
        /// The file.
        path: String,
        /// The top-level design key found beside `design`.
        key: String,
    },
    /// The JSON is not a design.
    #[error("{path}: not a design: at `{key}`: {message}")]
    NotADesign {
        /// The file.
        path: String,
        /// The path of the offending key.
        key: String,
        /// What is wrong with it.
        message: String,
    },
}

/// One rod of the device (SI units, names as in docs/MODEL.md §4). As JSON an object whose keys
/// are the [`RodValue`]s' JSON keys (`beta_rad`, `x_o_m`, …); every key of the paper's nine is
/// required, the damper's `c_n_s_per_m` is optional (absent = 0, and a rod without a damper is
/// written without it, so damper-free files are the paper's format byte for byte); unknown and
/// repeated keys are refused.
#[derive(Clone, Copy, Debug, PartialEq)]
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
    /// Damper coefficient c (N·s/m) of the viscous damper in parallel with the spring (0 = none).
    pub c_n_s_per_m: f64,
}

impl Rod {
    /// The value `v` of this rod (unit of `v`).
    pub fn get(&self, v: RodValue) -> f64 {
        match v {
            RodValue::Beta => self.beta_rad,
            RodValue::XO => self.x_o_m,
            RodValue::YO => self.y_o_m,
            RodValue::ZO => self.z_o_m,
            RodValue::K => self.k_n_per_m,
            RodValue::Delta => self.delta_m,
            RodValue::M => self.m_kg,
            RodValue::DM => self.d_m_m,
            RodValue::DS => self.d_s_m,
            RodValue::C => self.c_n_s_per_m,
        }
    }

    /// Set the value `v` of this rod to `x` (unit of `v`).
    pub fn set(&mut self, v: RodValue, x: f64) {
        let field = match v {
            RodValue::Beta => &mut self.beta_rad,
            RodValue::XO => &mut self.x_o_m,
            RodValue::YO => &mut self.y_o_m,
            RodValue::ZO => &mut self.z_o_m,
            RodValue::K => &mut self.k_n_per_m,
            RodValue::Delta => &mut self.delta_m,
            RodValue::M => &mut self.m_kg,
            RodValue::DM => &mut self.d_m_m,
            RodValue::DS => &mut self.d_s_m,
            RodValue::C => &mut self.c_n_s_per_m,
        };
        *field = x;
    }

    fn to_array(self) -> [f64; VALUES_PER_ROD] {
        RodValue::ALL.map(|v| self.get(v))
    }

    /// From the first values of `a` in design-vector order: the paper's nine, or all ten (a
    /// missing damper coefficient is 0).
    fn from_array(a: &[f64]) -> Rod {
        let mut r = Rod::inactive();
        for v in RodValue::ALL.into_iter().take(a.len()) {
            r.set(v, a[v.index()]);
        }
        r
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
            c_n_s_per_m: 0.0,
        }
    }
}

/// A device design: the rods and the body-weight support.
///
/// As JSON: `{"f_g_N": 675.6, "rods": [{"beta_rad": …, "x_o_m": …, …}, …]}`; every key carries
/// its unit.
#[derive(Clone, Debug, PartialEq)]
pub struct Design {
    /// The rods, in order (rod 1 first).
    pub rods: Vec<Rod>,
    /// Body-weight support f_g (N), upward at the pelvis COM.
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

    /// The same design with `n` rods: its first `n` rods, then inactive ones
    /// ([`Rod::inactive`]) up to `n`; f_g unchanged. An inactive rod exerts no force and carries
    /// no mass, so padding leaves the dynamics unchanged.
    pub fn with_rod_count(&self, n: usize) -> Design {
        let mut d = self.clone();
        d.rods.resize(n, Rod::inactive());
        d
    }

    /// Number of design values, 10 per rod + f_g.
    pub fn len_for(rods: usize) -> usize {
        VALUES_PER_ROD * rods + 1
    }

    /// Whether any rod carries a damper (c > 0).
    pub fn has_dampers(&self) -> bool {
        self.rods.iter().any(|r| r.c_n_s_per_m != 0.0)
    }

    /// Flat design vector: rod 1's ten values, …, rod n's, then f_g.
    pub fn to_vec(&self) -> Vec<f64> {
        let mut v: Vec<f64> = self.rods.iter().flat_map(|r| r.to_array()).collect();
        v.push(self.f_g_n);
        v
    }

    /// From a flat vector of 10n + 1 values.
    pub fn from_slice(v: &[f64]) -> Result<Design, ModelError> {
        let k = VALUES_PER_ROD;
        if v.len() < k + 1 || (v.len() - 1) % k != 0 {
            return Err(ModelError::WrongLength {
                expected: Self::len_for(DEFAULT_RODS),
                got: v.len(),
            });
        }
        let n = (v.len() - 1) / k;
        Ok(Design {
            rods: (0..n)
                .map(|i| Rod::from_array(&v[k * i..k * i + k]))
                .collect(),
            f_g_n: v[k * n],
        })
    }

    /// The optimizer's search box (Table 1) of every design value: (lower, upper) vectors in
    /// design-vector order, f_g up to `body_weight_n` (N).
    pub fn bounds(rods: usize, body_weight_n: f64) -> (Vec<f64>, Vec<f64>) {
        DesignValue::all(rods)
            .map(|v| {
                let r = v.search(body_weight_n);
                (r.lower, r.upper)
            })
            .unzip()
    }

    /// Check every value is finite, inside its admissible range, and every anchor outside the
    /// keep-out. The error names the first offending value.
    pub fn validate(&self, body_weight_n: f64) -> Result<(), ModelError> {
        let n = self.rods.len();
        if !(1..=MAX_RODS).contains(&n) {
            return Err(ModelError::RodCount {
                got: n,
                min: 1,
                max: MAX_RODS,
            });
        }
        for (v, x) in DesignValue::all(n).zip(self.to_vec()) {
            quantity::check(Named::Design(v), v.admissible(body_weight_n), x)?;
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

    /// A preset name (`table2`, `none`) or a JSON file: a design object, or any object with a
    /// `design` field holding one (such as an optimizer result).
    pub fn load(spec: &str) -> Result<Design, DesignFileError> {
        if let Some(d) = Self::preset(spec) {
            return Ok(d);
        }
        // A regular file of at most 64 MiB (not /dev/zero, not a FIFO), read whole.
        let text =
            atomic_file::read_text_bounded(std::path::Path::new(spec), atomic_file::JSON_CAP_BYTES)
                .map_err(|source| DesignFileError::Unreadable {
                    spec: spec.to_string(),
                    source,
                })?;
        let value: serde_json::Value =
            json::from_str_strict(&text).map_err(|source| DesignFileError::NotJson {
                path: spec.to_string(),
                source,
            })?;
        let inner = match value.get(DESIGN_KEY) {
            Some(inner) => {
                // One form or the other: a design object, or a file holding one under `design`.
                if let Some(key) = [RODS_KEY.to_string(), SUPPORT_FORCE.json_key()]
                    .into_iter()
                    .find(|k| value.get(k).is_some())
                {
                    return Err(DesignFileError::MixedForms {
                        path: spec.to_string(),
                        key,
                    });
                }
                inner.clone()
            }
            None => value,
        };
        serde_path_to_error::deserialize(inner).map_err(|e| DesignFileError::NotADesign {
            path: spec.to_string(),
            key: e.path().to_string(),
            message: e.inner().to_string(),
        })
    }

    /// Every design value by its structured name (`device.rod[3].x_o` → value, SI units): the
    /// start values that give the design to a run described by structured names (a co-simulation host).
    /// A damper coefficient of 0 is left out (it is the default: a damper-free design gives the
    /// paper's 9n + 1 values).
    pub fn structured_values(&self) -> std::collections::BTreeMap<String, f64> {
        DesignValue::all(self.rods.len())
            .zip(self.to_vec())
            .filter(|(v, x)| !(matches!(v, DesignValue::Rod(_, RodValue::C)) && *x == 0.0))
            .map(|(v, x)| (v.structured_name(), x))
            .collect()
    }

    /// The design as pretty JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("a design always serializes")
    }
}

// JSON: the keys are the quantities' JSON keys (`quantity::Quantity::json_key`), so the design
// file format, the pins, the structured names and the error messages cannot drift apart.

impl Serialize for Rod {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        // A rod without a damper is written in the paper's nine keys (absent c = 0).
        let values: Vec<RodValue> = RodValue::ALL
            .into_iter()
            .filter(|&v| v != RodValue::C || self.c_n_s_per_m != 0.0)
            .collect();
        let mut m = s.serialize_map(Some(values.len()))?;
        for v in values {
            m.serialize_entry(&v.quantity().json_key(), &self.get(v))?;
        }
        m.end()
    }
}

impl<'de> Deserialize<'de> for Rod {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct RodVisitor;
        impl<'de> Visitor<'de> for RodVisitor {
            type Value = Rod;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a rod object with the keys ")?;
                f.write_str(&rod_keys().join(", "))
            }
            fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Rod, A::Error> {
                let mut values: [Option<f64>; VALUES_PER_ROD] = [None; VALUES_PER_ROD];
                while let Some(key) = map.next_key::<String>()? {
                    let v = RodValue::ALL
                        .into_iter()
                        .find(|v| v.quantity().json_key() == key)
                        .ok_or_else(|| {
                            de::Error::custom(format!(
                                "unknown rod key `{key}` (the keys are {})",
                                rod_keys().join(", ")
                            ))
                        })?;
                    if values[v.index()].is_some() {
                        return Err(de::Error::custom(format!("rod key `{key}` given twice")));
                    }
                    values[v.index()] = Some(map.next_value()?);
                }
                let mut rod = Rod::inactive();
                // The damper is optional: absent = no damper.
                rod.c_n_s_per_m = values[RodValue::C.index()].unwrap_or(0.0);
                for v in RodValue::PAPER {
                    let x = values[v.index()].ok_or_else(|| {
                        de::Error::custom(format!("rod key `{}` missing", v.quantity().json_key()))
                    })?;
                    rod.set(v, x);
                }
                Ok(rod)
            }
        }
        d.deserialize_map(RodVisitor)
    }
}

fn rod_keys() -> Vec<String> {
    RodValue::ALL.map(|v| v.quantity().json_key()).to_vec()
}

impl Serialize for Design {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut m = s.serialize_map(Some(2))?;
        m.serialize_entry(RODS_KEY, &self.rods)?;
        m.serialize_entry(&SUPPORT_FORCE.json_key(), &self.f_g_n)?;
        m.end()
    }
}

/// The key of the rod list in a design object.
const RODS_KEY: &str = "rods";

/// The key under which a result file holds its design.
const DESIGN_KEY: &str = "design";

impl<'de> Deserialize<'de> for Design {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct DesignVisitor;
        impl<'de> Visitor<'de> for DesignVisitor {
            type Value = Design;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                write!(
                    f,
                    "a design object with the keys `{}` and `{RODS_KEY}`",
                    SUPPORT_FORCE.json_key()
                )
            }
            fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Design, A::Error> {
                let support_key = SUPPORT_FORCE.json_key();
                let (mut rods, mut f_g_n): (Option<Vec<Rod>>, Option<f64>) = (None, None);
                while let Some(key) = map.next_key::<String>()? {
                    if key == RODS_KEY {
                        if rods.is_some() {
                            return Err(de::Error::custom("design key `rods` given twice"));
                        }
                        rods = Some(map.next_value()?);
                    } else if key == support_key {
                        if f_g_n.is_some() {
                            return Err(de::Error::custom(format!(
                                "design key `{support_key}` given twice"
                            )));
                        }
                        f_g_n = Some(map.next_value()?);
                    } else {
                        return Err(de::Error::custom(format!(
                            "unknown design key `{key}` (the keys are `{support_key}` and \
                             `{RODS_KEY}`)"
                        )));
                    }
                }
                Ok(Design {
                    rods: rods.ok_or_else(|| de::Error::missing_field(RODS_KEY))?,
                    f_g_n: f_g_n.ok_or_else(|| {
                        de::Error::custom(format!("design key `{support_key}` missing"))
                    })?,
                })
            }
        }
        d.deserialize_map(DesignVisitor)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn design_json_round_trips_with_the_quantity_keys() {
        let text = Design::table2().to_json();
        assert!(text.contains("\"f_g_N\""));
        assert!(text.contains("\"x_o_m\""));
        let back: Design = serde_json::from_str(&text).unwrap();
        assert_eq!(back, Design::table2());
    }

    #[test]
    fn the_committed_study_designs_still_load_and_write_back_the_same_text() {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/study");
        let mut n = 0;
        for e in std::fs::read_dir(dir).unwrap() {
            let path = e.unwrap().path();
            if path.to_string_lossy().ends_with(".design.json") {
                let text = std::fs::read_to_string(&path).unwrap();
                let d = Design::load(path.to_str().unwrap()).unwrap();
                assert_eq!(d.rods.len(), 6);
                assert_eq!(
                    d.to_json().trim_end(),
                    text.trim_end(),
                    "{}",
                    path.display()
                );
                n += 1;
            }
        }
        // Ten paper and periodic optima; a snapshot with the section "gaits that last" adds
        // ten stable-objective ones (with dampers: written with `c_n_s_per_m`) and, run with
        // `--stable-seeds`, each case's damped optimum at the extra seeds.
        assert!(n >= 10 && n % 5 == 0, "{n} designs in docs/study");
    }

    #[test]
    fn dampers_are_optional_in_files_and_written_only_where_present() {
        let paper = serde_json::to_string(&Rod::inactive()).unwrap();
        assert!(!paper.contains("c_n_s_per_m"), "{paper}");
        let mut damped = Rod::inactive();
        damped.c_n_s_per_m = 30.0;
        let text = serde_json::to_string(&damped).unwrap();
        assert!(text.contains("\"c_n_s_per_m\":30.0"), "{text}");
        assert_eq!(serde_json::from_str::<Rod>(&text).unwrap(), damped);
        assert_eq!(
            serde_json::from_str::<Rod>(&paper).unwrap().c_n_s_per_m,
            0.0
        );
        let mut d = Design::table2();
        assert!(!d.has_dampers());
        d.rods[2].c_n_s_per_m = 250.0;
        let e = d.validate(686.7).unwrap_err().to_string();
        assert!(e.contains("rod3.c"), "{e}");
        d.rods[2].c_n_s_per_m = 200.0;
        d.validate(686.7).unwrap();
        assert_eq!(Design::from_slice(&d.to_vec()).unwrap(), d);
        assert_eq!(d.to_vec().len(), 61);
    }

    #[test]
    fn supported_rod_counts_are_1_to_12() {
        let bw = 686.7;
        let with = |n: usize| Design {
            rods: vec![Rod::inactive(); n],
            f_g_n: 0.0,
        };
        for n in [1, 5, 7, 12] {
            with(n).validate(bw).unwrap();
        }
        for n in [0, 13, 1000] {
            let e = with(n).validate(bw).unwrap_err();
            assert_eq!(
                e,
                ModelError::RodCount {
                    got: n,
                    min: 1,
                    max: MAX_RODS
                }
            );
            assert!(e.to_string().contains("the paper's has 6"), "{e}");
        }
    }

    #[test]
    fn a_design_file_in_both_forms_is_refused() {
        let path = std::env::temp_dir().join(format!("pelvic-mixed-{}.json", std::process::id()));
        let d = Design::table2().to_json();
        let text = format!(r#"{{"design": {d}, "f_g_N": 10.0}}"#);
        std::fs::write(&path, text).unwrap();
        let e = Design::load(path.to_str().unwrap())
            .unwrap_err()
            .to_string();
        assert!(e.contains("`f_g_N` beside `design`"), "{e}");
        let text = format!(r#"{{"design": {d}, "objective": 3.0}}"#);
        std::fs::write(&path, text).unwrap();
        assert_eq!(
            Design::load(path.to_str().unwrap()).unwrap(),
            Design::table2()
        );
        std::fs::write(&path, d.replacen("\"x_o_m\"", "\"y_o_m\"", 1)).unwrap();
        let e = Design::load(path.to_str().unwrap())
            .unwrap_err()
            .to_string();
        assert!(e.contains("given twice"), "{e}");
        let _ = std::fs::remove_file(path);
    }

    #[test]
    fn rod_json_refuses_unknown_repeated_and_missing_keys() {
        let good = serde_json::to_string(&Rod::inactive()).unwrap();
        assert!(serde_json::from_str::<Rod>(&good).is_ok());
        let unknown = good.replacen("\"x_o_m\"", "\"anchor_x\"", 1);
        let e = serde_json::from_str::<Rod>(&unknown)
            .unwrap_err()
            .to_string();
        assert!(e.contains("unknown rod key `anchor_x`"), "{e}");
        let repeated = good.replacen("\"y_o_m\"", "\"x_o_m\"", 1);
        let e = serde_json::from_str::<Rod>(&repeated)
            .unwrap_err()
            .to_string();
        assert!(e.contains("given twice"), "{e}");
        let missing = r#"{"beta_rad": 0.0}"#;
        let e = serde_json::from_str::<Rod>(missing)
            .unwrap_err()
            .to_string();
        assert!(e.contains("missing"), "{e}");
    }
}
