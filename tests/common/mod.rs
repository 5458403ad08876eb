//! Helpers shared by the integration tests.
#![allow(dead_code)]

use pelvic_core::model::device::{Design, Rod, KEEP_OUT_RADIUS_M};

/// A small deterministic generator (SplitMix64) so tests need no extra crate.
pub struct Rng(pub u64);

impl Rng {
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [a, b).
    pub fn uniform(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * ((self.next_u64() >> 11) as f64 / (1u64 << 53) as f64)
    }
}

/// A random design inside the bounds and outside the keep-out.
pub fn random_design(rng: &mut Rng, body_weight_n: f64) -> Design {
    let rods = (0..6)
        .map(|_| {
            let (mut x, mut y);
            loop {
                x = rng.uniform(-1.5, 1.5);
                y = rng.uniform(-1.5, 1.5);
                if x.hypot(y) >= KEEP_OUT_RADIUS_M {
                    break;
                }
            }
            Rod {
                beta_rad: rng.uniform(-std::f64::consts::PI, std::f64::consts::PI),
                x_o_m: x,
                y_o_m: y,
                z_o_m: rng.uniform(-0.8, 1.5),
                k_n_per_m: rng.uniform(0.0, 150.0),
                delta_m: rng.uniform(-0.35, 0.35),
                m_kg: rng.uniform(0.0, 1.5),
                d_m_m: rng.uniform(0.166, 1.0),
                d_s_m: rng.uniform(0.166, 1.0),
            }
        })
        .collect();
    Design {
        rods,
        f_g_n: rng.uniform(0.0, body_weight_n),
    }
}
