//! The subject: segment masses, lengths and inertias from body mass and height (docs/MODEL.md §2,
//! Winter 2009 proportions, de Leva 1996 long-axis gyration, OpenSim gait2354 hip centres).
//! Every field is public and may be overridden after [`Subject::from_mass_height`].

use crate::model::error::ModelError;
use crate::quantity::{self, CaseValue, Named};
use serde::{Deserialize, Serialize};

/// Height at which the fixed lengths of docs/MODEL.md §2 are given (m); the default subject's.
pub const REFERENCE_HEIGHT_M: f64 = 1.74;

/// The default subject's body mass (kg), docs/MODEL.md §2.
pub const DEFAULT_MASS_KG: f64 = 70.0;

/// Segment parameters of one subject (SI units throughout).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Subject {
    /// Body mass M (kg).
    pub mass_kg: f64,
    /// Body height H (m).
    pub height_m: f64,
    /// Pelvis mass (kg), 0.142 M.
    pub pelvis_mass_kg: f64,
    /// Pelvis principal inertia about its COM in the pelvis frame, (I_xx, I_yy, I_zz) (kg·m²),
    /// of a uniform elliptic cylinder (semi-axes a_x = 0.0955 H, a_y = 0.10 m, height 0.20 m at
    /// 1.74 m, scaled with H).
    pub pelvis_inertia_kgm2: [f64; 3],
    /// Right hip joint centre in the pelvis frame (m); the left one is its mirror (x → −x).
    pub hip_right_m: [f64; 3],
    /// Thigh mass (kg), 0.100 M.
    pub thigh_mass_kg: f64,
    /// Thigh length hip–knee (m), 0.245 H.
    pub thigh_length_m: f64,
    /// Thigh COM distance from the hip as a fraction of its length (0.433).
    pub thigh_com_fraction: f64,
    /// Thigh transverse radius of gyration about its COM, fraction of length (0.323).
    pub thigh_gyration_transverse: f64,
    /// Thigh long-axis radius of gyration, fraction of length (0.149).
    pub thigh_gyration_long: f64,
    /// Shank mass (kg), 0.0465 M.
    pub shank_mass_kg: f64,
    /// Shank length knee–ankle (m), 0.246 H.
    pub shank_length_m: f64,
    /// Shank COM distance from the knee, fraction of its length (0.433).
    pub shank_com_fraction: f64,
    /// Shank transverse radius of gyration, fraction of length (0.302).
    pub shank_gyration_transverse: f64,
    /// Shank long-axis radius of gyration, fraction of length (0.103).
    pub shank_gyration_long: f64,
    /// Foot mass (kg), 0.0145 M, a point mass at the distal end of the shank.
    pub foot_mass_kg: f64,
    /// Upper body above the pelvis (head, arms, trunk) (kg), (0.678 − 0.142) M.
    pub upper_body_mass_kg: f64,
}

impl Subject {
    /// Winter 2009 proportions for body mass `mass_kg` and height `height_m`.
    pub fn from_mass_height(mass_kg: f64, height_m: f64) -> Result<Self, ModelError> {
        for (q, v) in [(CaseValue::Mass, mass_kg), (CaseValue::Height, height_m)] {
            quantity::check_admissible(Named::Case(q, 0), v)?;
        }
        let m = mass_kg;
        let sh = height_m / REFERENCE_HEIGHT_M;
        let pelvis_mass_kg = 0.142 * m;
        let (ax, ay, h) = (0.0955 * height_m, 0.10 * sh, 0.20 * sh);
        let pelvis_inertia_kgm2 = [
            pelvis_mass_kg * (3.0 * ay * ay + h * h) / 12.0,
            pelvis_mass_kg * (3.0 * ax * ax + h * h) / 12.0,
            pelvis_mass_kg * (ax * ax + ay * ay) / 4.0,
        ];
        Ok(Subject {
            mass_kg,
            height_m,
            pelvis_mass_kg,
            pelvis_inertia_kgm2,
            hip_right_m: [0.0835 * sh, 0.0, -0.0661 * sh],
            thigh_mass_kg: 0.100 * m,
            thigh_length_m: 0.245 * height_m,
            thigh_com_fraction: 0.433,
            thigh_gyration_transverse: 0.323,
            thigh_gyration_long: 0.149,
            shank_mass_kg: 0.0465 * m,
            shank_length_m: 0.246 * height_m,
            shank_com_fraction: 0.433,
            shank_gyration_transverse: 0.302,
            shank_gyration_long: 0.103,
            foot_mass_kg: 0.0145 * m,
            upper_body_mass_kg: (0.678 - 0.142) * m,
        })
    }

    /// The default subject: 70 kg, 1.74 m.
    pub fn default_subject() -> Self {
        Self::from_mass_height(DEFAULT_MASS_KG, REFERENCE_HEIGHT_M)
            .expect("default subject is valid")
    }

    /// Body weight M·g (N) for gravity `g_m_s2`.
    pub fn body_weight_n(&self, g_m_s2: f64) -> f64 {
        self.mass_kg * g_m_s2
    }

    /// Leg length l_t + l_s (m).
    pub fn leg_length_m(&self) -> f64 {
        self.thigh_length_m + self.shank_length_m
    }

    /// Check every field is finite and physically meaningful (masses ≥ 0, lengths > 0).
    pub fn validate(&self) -> Result<(), ModelError> {
        let nonneg = [
            ("subject.mass_kg", self.mass_kg),
            ("subject.pelvis_mass_kg", self.pelvis_mass_kg),
            ("subject.thigh_mass_kg", self.thigh_mass_kg),
            ("subject.shank_mass_kg", self.shank_mass_kg),
            ("subject.foot_mass_kg", self.foot_mass_kg),
            ("subject.upper_body_mass_kg", self.upper_body_mass_kg),
            ("subject.pelvis_inertia_xx", self.pelvis_inertia_kgm2[0]),
            ("subject.pelvis_inertia_yy", self.pelvis_inertia_kgm2[1]),
            ("subject.pelvis_inertia_zz", self.pelvis_inertia_kgm2[2]),
            (
                "subject.thigh_gyration_transverse",
                self.thigh_gyration_transverse,
            ),
            ("subject.thigh_gyration_long", self.thigh_gyration_long),
            (
                "subject.shank_gyration_transverse",
                self.shank_gyration_transverse,
            ),
            ("subject.shank_gyration_long", self.shank_gyration_long),
            ("subject.thigh_com_fraction", self.thigh_com_fraction),
            ("subject.shank_com_fraction", self.shank_com_fraction),
        ];
        for (name, v) in nonneg {
            if !v.is_finite() {
                return Err(ModelError::NotFinite {
                    name: name.into(),
                    value: v,
                });
            }
            if v < 0.0 {
                return Err(ModelError::InvalidParameter {
                    name: name.into(),
                    value: v,
                    reason: "must be ≥ 0".into(),
                });
            }
        }
        for (name, v) in [
            ("subject.height_m", self.height_m),
            ("subject.thigh_length_m", self.thigh_length_m),
            ("subject.shank_length_m", self.shank_length_m),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(ModelError::InvalidParameter {
                    name: name.into(),
                    value: v,
                    reason: "must be > 0".into(),
                });
            }
        }
        for (i, v) in self.hip_right_m.iter().enumerate() {
            if !v.is_finite() {
                return Err(ModelError::NotFinite {
                    name: format!("subject.hip_right_m[{i}]"),
                    value: *v,
                });
            }
        }
        Ok(())
    }
}
