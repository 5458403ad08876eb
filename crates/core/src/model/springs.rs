//! The device as the dynamics sees it: springs (with their optional parallel dampers,
//! docs/MODEL.md §9.1) with their unstretched lengths fixed at the start, the point masses reduced
//! to mass tensors, and the rods' forces and moment.

use crate::model::device::Design;
use crate::model::dynamics::{Instant, Model, RodInstant};
use crate::model::error::ModelError;
use crate::model::kinematics::PelvisKinematics;
use crate::model::mass::MassTensors;
use crate::model::scalar::{self, Real};
use nalgebra::Vector3;

/// One spring of a built device: geometry in P, anchor in N, unstretched length.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DeviceRod {
    /// Spring attachment s_i in P (m).
    pub attach_p: Vector3<f64>,
    /// Anchor A_i in N (m).
    pub anchor_n: Vector3<f64>,
    /// Stiffness (N/m).
    pub k: f64,
    /// Unstretched length L0 = L* − δ (m); negative = pulley spring.
    pub l0: f64,
    /// Damper coefficient c (N·s/m) in parallel with the spring; 0 = no damper.
    pub c: f64,
}

impl DeviceRod {
    /// Whether the rod pulls on the pelvis at all (a spring or a damper).
    pub fn acts(&self) -> bool {
        self.k != 0.0 || self.c != 0.0
    }
}

/// A design made ready to simulate from a start time t0: unstretched lengths fixed in the
/// reference pose at t0, the point masses reduced to mass tensors.
#[derive(Clone, Debug, PartialEq)]
pub struct Device {
    /// The springs (rods with k = 0 are kept, with zero force).
    pub rods: Vec<DeviceRod>,
    /// Body-weight support (N).
    pub f_g_n: f64,
    /// Pelvis + point masses (P frame).
    pub fixed: MassTensors,
    /// The start time the unstretched lengths refer to (s).
    pub t0: f64,
}

/// Forces of one spring at an instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SpringState {
    /// Length L (m).
    pub length_m: f64,
    /// Tension T = k(L − L0) (N) of the spring alone; negative = compression.
    pub tension_n: f64,
    /// Rate of change of the length L̇ (m/s).
    pub length_rate_m_s: f64,
    /// Axial force of the damper c·L̇ (N), added to the tension; 0 without a damper.
    pub damper_n: f64,
    /// Force on the pelvis (T + c·L̇)·ℓ/L (N, N frame).
    pub force_n: Vector3<f64>,
}

impl Model {
    /// Pelvis + point masses of a design, P frame.
    pub fn fixed_tensors(&self, design: &Design) -> MassTensors {
        let mut t = self.pelvis;
        for r in &design.rods {
            let u = Vector3::new(r.beta_rad.cos(), r.beta_rad.sin(), 0.0);
            t += &MassTensors::point(r.m_kg, &(u * r.d_m_m));
        }
        t
    }

    /// Validate `design` and fix its unstretched lengths in the reference pose at `t0_s`.
    pub fn build_device(&self, design: &Design, t0_s: f64) -> Result<Device, ModelError> {
        design.validate(self.body_weight_n())?;
        let g = self.gait.sample(t0_s);
        let kin = PelvisKinematics::new(&g.q_d, &g.qd_d);
        let rods = design
            .rods
            .iter()
            .map(|r| {
                let u = Vector3::new(r.beta_rad.cos(), r.beta_rad.sin(), 0.0);
                let attach_p = u * r.d_s_m;
                let anchor_n = Vector3::new(r.x_o_m, r.y_o_m, r.z_o_m);
                let l_star = (anchor_n - (g.r_g + kin.r * attach_p)).norm();
                DeviceRod {
                    attach_p,
                    anchor_n,
                    k: r.k_n_per_m,
                    l0: l_star - r.delta_m,
                    c: r.c_n_s_per_m,
                }
            })
            .collect();
        Ok(Device {
            rods,
            f_g_n: design.f_g_n,
            fixed: self.fixed_tensors(design),
            t0: t0_s,
        })
    }

    /// Springs' and dampers' moment about the stance hip (P frame, N·m) of the device of
    /// instant `inst` (its COM position and velocity, the rods' time-only data) with the pelvis
    /// at `kin`; errors on a spring shorter than `min_length_m` (m) or of zero length (judged on
    /// the value). Writes each rod's state (its values) into `out` when given. Generic over the
    /// kernel's scalar ([`Real`]).
    #[inline]
    pub fn spring_moment<S: Real>(
        &self,
        inst: &Instant,
        kin: &PelvisKinematics<S>,
        mut out: Option<&mut [SpringState]>,
        min_length_m: f64,
    ) -> Result<Vector3<S>, ModelError> {
        let dev = inst.dev;
        let v_g_p = scalar::mat_t_vec_f(&kin.r, &inst.v_g);
        let mut moment = scalar::zeros::<S>();
        for (i, rod) in dev.rods.iter().enumerate() {
            if !rod.acts() && out.is_none() {
                continue;
            }
            let rel = match inst.rods.get(i) {
                Some(r) => *r,
                None => RodInstant {
                    anchor_rel_n: rod.anchor_n - inst.r_g,
                    attach_rel_hip_p: rod.attach_p - inst.terms.hip_p,
                },
            };
            let ell = scalar::sub_f(
                &scalar::mat_t_vec_f(&kin.r, &rel.anchor_rel_n),
                &rod.attach_p,
            );
            let len = scalar::norm(&ell);
            // NaN lengths count as collapsed too; a damper needs the direction as much as a
            // spring does.
            if rod.acts() {
                if let Some(len_m) = len.find_value(|l| !(l > 0.0 && l >= min_length_m)) {
                    return Err(ModelError::SpringCollapsed {
                        rod: i + 1,
                        time_s: inst.t,
                        length_m: len_m,
                        min_length_m: self.options.spring_min_length_m,
                    });
                }
            }
            let tension = (len - rod.l0) * rod.k;
            // L̇ = −(ℓ/L)·v_s, v_s = ṙ_G + ω × (R s) the attachment's velocity (P components).
            let length_rate = if rod.c == 0.0 && out.is_none() {
                S::from_f64(0.0)
            } else {
                -scalar::dot(
                    &ell,
                    &(v_g_p + scalar::cross_by_f(&kin.omega_p, &rod.attach_p)),
                ) / len
            };
            let damper = length_rate * rod.c;
            let f = if !rod.acts() {
                scalar::zeros::<S>()
            } else {
                ell * ((tension + damper) / len)
            };
            moment += scalar::cross_f(&rel.attach_rel_hip_p, &f);
            if let Some(o) = out.as_deref_mut() {
                o[i] = SpringState {
                    length_m: len.re(),
                    tension_n: tension.re(),
                    length_rate_m_s: length_rate.re(),
                    damper_n: damper.re(),
                    force_n: scalar::re(&scalar::mat_vec(&kin.r, &f)),
                };
            }
        }
        Ok(moment)
    }
}

/// Length L (m) and its rate L̇ (m/s) of `rod` with the pelvis at `kin`, its COM at `r_g` (m)
/// moving at `v_g` (m/s, N frame).
pub fn rod_length_and_rate(
    rod: &DeviceRod,
    kin: &PelvisKinematics,
    r_g: &Vector3<f64>,
    v_g: &Vector3<f64>,
) -> (f64, f64) {
    let rt = kin.r.transpose();
    let ell = rt * (rod.anchor_n - r_g) - rod.attach_p;
    let len = ell.norm();
    let rate = -ell.dot(&(rt * v_g + kin.omega_p.cross(&rod.attach_p))) / len;
    (len, rate)
}
