//! The box `[lower, upper]` and the boundary transformation.
//!
//! The optimizer works in normalized coordinates `y ∈ [0, 1]ⁿ` with `x = lo + (hi − lo) y`,
//! and its search distribution lives in an unbounded *genotype* space mapped onto `[0, 1]`
//! coordinate-wise by [`to_unit`]: a linear–quadratic periodic transformation, the idea of
//! pycma's `BoundTransform` (Hansen's `BoxConstraintsLinQuadTransformation`), written here
//! from its description. It is the identity on `[a, 1 − a]` (`a` = [`MARGIN`]), a quadratic
//! `(g + a)² / 4a` that reaches the bound with zero slope at `g = −a` (mirror image at the
//! upper bound), and is reflected about `−a` and `1 + a`, hence periodic with period
//! `2 (1 + 2a)`. The map is C¹, so an optimum on the boundary becomes a smooth interior
//! minimum in genotype space.

use nalgebra::DVector;

use crate::error::CmaesError;

/// Width of the quadratic zone of the boundary transformation, in normalized coordinates.
pub(crate) const MARGIN: f64 = 0.05;

/// The user's box, validated: finite bounds, `lower < upper`, finite widths.
#[derive(Debug, Clone)]
pub(crate) struct BoxBounds {
    lower: Vec<f64>,
    upper: Vec<f64>,
    width: Vec<f64>,
}

impl BoxBounds {
    /// Errors: no component, `upper` of another length, a non-finite bound or width, or
    /// `lower ≥ upper` (the first offending coordinate is named).
    pub(crate) fn new(lower: &[f64], upper: &[f64]) -> Result<Self, CmaesError> {
        let n = lower.len();
        if n == 0 {
            return Err(CmaesError::EmptyBounds);
        }
        if upper.len() != n {
            return Err(CmaesError::DimensionMismatch {
                what: "upper bounds",
                expected: n,
                found: upper.len(),
            });
        }
        let mut width = Vec::with_capacity(n);
        for (index, (&lo, &hi)) in lower.iter().zip(upper).enumerate() {
            if !lo.is_finite() || !hi.is_finite() || !(hi - lo).is_finite() {
                return Err(CmaesError::NonFiniteBound {
                    index,
                    lower: lo,
                    upper: hi,
                });
            }
            if lo >= hi {
                return Err(CmaesError::EmptyInterval {
                    index,
                    lower: lo,
                    upper: hi,
                });
            }
            width.push(hi - lo);
        }
        Ok(Self {
            lower: lower.to_vec(),
            upper: upper.to_vec(),
            width,
        })
    }

    /// Dimension of the box.
    pub(crate) fn dimension(&self) -> usize {
        self.lower.len()
    }

    /// Genotype of the first run's mean: the box centre for `None`, else the preimage of
    /// `mean` (user coordinates). Errors: wrong length, or a coordinate outside the box or
    /// not finite.
    pub(crate) fn initial_genotype(
        &self,
        mean: Option<&[f64]>,
    ) -> Result<DVector<f64>, CmaesError> {
        let n = self.dimension();
        let Some(m) = mean else {
            return Ok(DVector::from_element(n, 0.5));
        };
        if m.len() != n {
            return Err(CmaesError::DimensionMismatch {
                what: "initial mean",
                expected: n,
                found: m.len(),
            });
        }
        let mut g = DVector::zeros(n);
        for (index, &value) in m.iter().enumerate() {
            let (lo, hi) = (self.lower[index], self.upper[index]);
            if !(value >= lo && value <= hi) {
                return Err(CmaesError::MeanOutsideBox {
                    index,
                    value,
                    lower: lo,
                    upper: hi,
                });
            }
            g[index] = from_unit((value - lo) / self.width[index]);
        }
        Ok(g)
    }

    /// Maps a genotype point to user coordinates, inside the box (clamped against rounding).
    pub(crate) fn to_user(&self, g: &[f64]) -> Vec<f64> {
        g.iter()
            .zip(self.lower.iter().zip(&self.upper).zip(&self.width))
            .map(|(&gi, ((&lo, &hi), &w))| (lo + w * to_unit(gi)).clamp(lo, hi))
            .collect()
    }
}

/// Maps a genotype coordinate onto [0, 1]: periodic reflection into `[−a, 1 + a]`, then the
/// identity on `[a, 1 − a]` and quadratic ramps reaching the bounds with zero slope.
pub(crate) fn to_unit(g: f64) -> f64 {
    if !g.is_finite() {
        return 0.5;
    }
    let lo = -MARGIN;
    let span = 1.0 + 2.0 * MARGIN;
    let mut y = g;
    if !(lo..=lo + span).contains(&y) {
        let period = 2.0 * span;
        let mut t = (y - lo) % period;
        if t < 0.0 {
            t += period;
        }
        if t > span {
            t = period - t;
        }
        y = lo + t;
    }
    let u = if y < MARGIN {
        (y + MARGIN) * (y + MARGIN) / (4.0 * MARGIN)
    } else if y > 1.0 - MARGIN {
        1.0 - (1.0 + MARGIN - y) * (1.0 + MARGIN - y) / (4.0 * MARGIN)
    } else {
        y
    };
    u.clamp(0.0, 1.0)
}

/// Inverse of [`to_unit`] on [0, 1] (the branch in `[−a, 1 + a]`).
pub(crate) fn from_unit(u: f64) -> f64 {
    let u = u.clamp(0.0, 1.0);
    if u < MARGIN {
        -MARGIN + 2.0 * (MARGIN * u).sqrt()
    } else if u > 1.0 - MARGIN {
        1.0 + MARGIN - 2.0 * (MARGIN * (1.0 - u)).sqrt()
    } else {
        u
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unit_transform_is_inside_continuous_and_inverted() {
        for i in -2000..=2000 {
            let g = i as f64 * 0.0037;
            let u = to_unit(g);
            assert!((0.0..=1.0).contains(&u));
            let u2 = to_unit(g + 1e-9);
            assert!((u2 - u).abs() <= 1.1e-9, "continuity at {g}");
        }
        for i in 0..=100 {
            let u = i as f64 / 100.0;
            assert!((to_unit(from_unit(u)) - u).abs() < 1e-14);
        }
        assert_eq!(to_unit(-MARGIN), 0.0);
        assert_eq!(to_unit(1.0 + MARGIN), 1.0);
        assert_eq!(to_unit(0.3), 0.3);
    }

    #[test]
    fn user_points_stay_in_the_box_and_the_mean_maps_back() {
        let b = BoxBounds::new(&[-1.0, 2.0], &[3.0, 2.5]).expect("valid box");
        for g in [-7.3, -0.05, 0.0, 0.4, 1.05, 12.9, f64::NAN] {
            let x = b.to_user(&[g, g]);
            assert!(
                (-1.0..=3.0).contains(&x[0]) && (2.0..=2.5).contains(&x[1]),
                "{x:?}"
            );
        }
        let mean = [0.0, 2.49];
        let g = b.initial_genotype(Some(&mean)).expect("inside");
        let back = b.to_user(g.as_slice());
        assert!((back[0] - mean[0]).abs() < 1e-12 && (back[1] - mean[1]).abs() < 1e-12);
        assert_eq!(
            b.initial_genotype(None).expect("centre").as_slice(),
            &[0.5, 0.5]
        );
    }
}
