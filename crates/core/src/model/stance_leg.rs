//! The stance leg (docs/MODEL.md §3): which leg is in stance at a time, where its ankle is on the
//! belt, its inverse kinematics, reach and ground reaction. Kinematic only: the pelvis
//! equations do not depend on it.

use crate::model::dynamics::Model;
use crate::model::error::ModelError;
use crate::model::kinematics::{
    rotation, stance_leg_ik, PelvisKinematics, Side, Stance, StanceLegPose,
};
use nalgebra::{Matrix3, Vector3};

impl Model {
    /// The stance interval containing `t_s` (s).
    pub fn stance(&self, t_s: f64) -> Stance {
        Stance::at(t_s, self.period())
    }

    /// Stance ankle position A(t) on the belt (m, N frame) for stance `side` at `t_s`:
    /// (σ·|hip x|, v·(t_mid − t), −H_a), t_mid the middle of the stance interval.
    pub fn stance_ankle(&self, t_s: f64, side: Side) -> Vector3<f64> {
        Vector3::new(
            side.sign() * self.subject.hip_right_m[0].abs(),
            self.gait.belt_speed_m_s * (self.stance(t_s).mid_s - t_s),
            -self.ankle_height_m,
        )
    }

    pub(crate) fn compute_ankle_height(&self) -> f64 {
        let reach = self.options.ankle_reach_fraction * self.subject.leg_length_m();
        let period = self.period();
        let n = 2000;
        let mut h_a = f64::INFINITY;
        for i in 0..=2 * n {
            // Both stance intervals, ends included (approached from inside).
            let frac = (i % (n + 1)) as f64 / n as f64;
            let (t, stance) = if i <= n {
                (frac * 0.5 * period, Stance::of_half_cycle(0, period))
            } else {
                (
                    (0.5 + frac * 0.5) * period,
                    Stance::of_half_cycle(1, period),
                )
            };
            let side = stance.side;
            let t_in = t.clamp(0.0, period * 0.999_999_999);
            let g = self.gait.sample(t_in);
            let kin = PelvisKinematics::new(&g.q_d, &g.qd_d);
            let hip = g.r_g + kin.r * self.hip(side);
            let dx = hip.x - side.sign() * self.subject.hip_right_m[0].abs();
            let dy = hip.y - self.gait.belt_speed_m_s * (stance.mid_s - t);
            let room = reach * reach - dx * dx - dy * dy;
            h_a = h_a.min(room.max(0.0).sqrt() - hip.z);
        }
        h_a
    }

    /// Stance-leg pose at `t_s` for pelvis angles `q` (inverse kinematics).
    pub fn stance_pose(
        &self,
        t_s: f64,
        stance: Side,
        r_g: &Vector3<f64>,
        r_p: &Matrix3<f64>,
    ) -> StanceLegPose {
        let hip = r_g + r_p * self.hip(stance);
        let ankle = self.stance_ankle(t_s, stance);
        stance_leg_ik(
            &hip,
            &ankle,
            r_p,
            self.subject.thigh_length_m,
            self.subject.shank_length_m,
            stance.sign(),
        )
    }

    /// The stance leg's hip–ankle distance over its length (l_t + l_s) at `t_s` (s) for pelvis
    /// angles `q` (rad) on the prescribed COM path: above 1 the leg cannot reach the belt.
    pub fn reach_ratio(&self, t_s: f64, q: &Vector3<f64>) -> f64 {
        let stance = self.stance(t_s).side;
        let r_g = self.gait.com_position(t_s);
        self.stance_pose(t_s, stance, &r_g, &rotation(q))
            .reach_ratio
    }

    /// As [`Model::stance_pose`], but an error when the leg cannot reach the ankle (for callers
    /// that need a true pose; the simulator itself goes on and reports the reach ratio).
    pub fn stance_pose_checked(
        &self,
        t_s: f64,
        stance: Side,
        r_g: &Vector3<f64>,
        r_p: &Matrix3<f64>,
    ) -> Result<StanceLegPose, ModelError> {
        let p = self.stance_pose(t_s, stance, r_g, r_p);
        if p.reach_ratio > 1.0 {
            Err(ModelError::LegOutOfReach {
                time_s: t_s,
                reach_ratio: p.reach_ratio,
            })
        } else {
            Ok(p)
        }
    }

    /// Ground reaction on the stance foot (N, N frame): the stance leg's Newton equation with
    /// the hip force `f_hip_n` (on the pelvis) and segment accelerations from a central
    /// difference (±0.1 ms) along the second-order Taylor path of q.
    pub fn ground_reaction(
        &self,
        t_s: f64,
        stance: Side,
        q: &Vector3<f64>,
        qd: &Vector3<f64>,
        qdd: &Vector3<f64>,
        f_hip_n: &Vector3<f64>,
    ) -> Vector3<f64> {
        let eps = 1e-4;
        let s = &self.subject;
        let ankle_ref = self.stance_ankle(t_s, stance);
        let points = |dt: f64| {
            let qq = q + qd * dt + qdd * (0.5 * dt * dt);
            let kin = PelvisKinematics::new(&qq, &Vector3::zeros());
            let g = self.gait.sample(t_s + dt);
            let hip = g.r_g + kin.r * self.hip(stance);
            let ankle = ankle_ref - Vector3::new(0.0, self.gait.belt_speed_m_s * dt, 0.0);
            let p = stance_leg_ik(
                &hip,
                &ankle,
                &kin.r,
                s.thigh_length_m,
                s.shank_length_m,
                stance.sign(),
            );
            let thigh = hip + (p.knee - hip) * s.thigh_com_fraction;
            let shank = p.knee + (ankle - p.knee) * s.shank_com_fraction;
            (thigh, shank)
        };
        let (t0, s0) = points(0.0);
        let (tp, sp) = points(eps);
        let (tm, sm) = points(-eps);
        let acc =
            |p: Vector3<f64>, c: Vector3<f64>, m: Vector3<f64>| (p - c * 2.0 + m) / (eps * eps);
        let gz = Vector3::new(0.0, 0.0, self.options.gravity_m_s2);
        // Foot: point mass at the ankle, moving with the belt (no acceleration).
        (acc(tp, t0, tm) + gz) * s.thigh_mass_kg
            + (acc(sp, s0, sm) + gz) * s.shank_mass_kg
            + gz * s.foot_mass_kg
            + f_hip_n
    }
}
