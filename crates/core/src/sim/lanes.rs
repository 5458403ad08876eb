//! One gait cycle of one design from four start states in lockstep: the state-dependent
//! kernel in [`F64x4`] (docs/MODEL.md §9.2). Stance switches and step times depend on time
//! only, so the four lanes take the same steps; the per-step checks (a non-finite state, the
//! divergence limit and the 1 mm rule on each lane's interpolant) are made lane by lane.

use crate::model::error::ModelError;
use crate::model::lanes::{F64x4, LANES};
use crate::sim::run::Status;
use crate::sim::simulator::{SegmentStages, Stage};
use crate::sim::step_check::{self, StepInterpolant};
use crate::sim::table::{self, SegmentSteps};
use crate::sim::Simulator;
use nalgebra::Vector3;

/// A state of four lanes: (q, q̇) (rad, rad/s) per lane.
type X4 = [F64x4; 6];

impl Simulator {
    /// The cycle map at four start states: lane i is what a copy of this simulator set to
    /// `starts[i]` (q, q̇ in rad, rad/s) reaches one stride T later
    /// (`set_state` + `advance_to(time() + T)`), bit for bit, with that run's error if it
    /// fails. The simulator itself is not changed. See [`Simulator::advance_lanes_to`].
    pub fn run_cycle_lanes(&self, starts: [[f64; 6]; LANES]) -> [Result<[f64; 6], ModelError>; 4] {
        self.advance_lanes_to(self.t + self.ctx.model.period(), starts)
    }

    /// Four runs of this simulator's design from the current time to `t_end_s` (s) in
    /// lockstep: lane i is what a copy set to `starts[i]` (q, q̇ in rad, rad/s) reaches with
    /// `advance_to(t_end_s)`, bit for bit, with that run's error if it fails (a cycle map, or
    /// a multiple-shooting segment after [`Simulator::start_segment`]). The simulator itself
    /// is not changed.
    ///
    /// The four runs share the design, the inputs and every time-only sample and go through
    /// the kernel together ([`F64x4`]); the steps and stance switches depend on time only, so
    /// they are the same in every lane. When any lane fails (an error of the kernel, a
    /// non-finite state, an angle beyond the limit or a spring below 1 mm), or the simulator
    /// has ended or `t_end_s` is not ahead, the four are run again one by one in `f64`, so
    /// every result and every error is that of the plain run: the lockstep pays off where
    /// failures are rare (difference columns, line-search trial points, shooting segments
    /// near an orbit).
    pub fn advance_lanes_to(
        &self,
        t_end_s: f64,
        starts: [[f64; 6]; LANES],
    ) -> [Result<[f64; 6], ModelError>; 4] {
        if matches!(self.status, Status::Running) && t_end_s.is_finite() && t_end_s > self.t {
            if let Some(ends) = self.lockstep_to(t_end_s, &starts) {
                return ends.map(Ok);
            }
        }
        starts.map(|x| {
            let mut sim = self.clone();
            sim.set_state(
                Vector3::new(x[0], x[1], x[2]),
                Vector3::new(x[3], x[4], x[5]),
            );
            sim.advance_to(t_end_s)?;
            Ok(sim.state6())
        })
    }

    /// The four states at `t_end_s` (s, > the current time), or `None` when any lane fails.
    /// The segments and steps are those of [`Simulator::advance_to`].
    fn lockstep_to(&self, t_end_s: f64, starts: &[[f64; 6]; LANES]) -> Option<[[f64; 6]; LANES]> {
        let mut x: X4 = [F64x4::default(); 6];
        for (i, xi) in x.iter_mut().enumerate() {
            *xi = F64x4(starts.map(|s| s[i]));
        }
        let half = 0.5 * self.ctx.model.period();
        let mut t = self.t;
        while let Some((seg_end, half_index)) = table::next_segment(t, t_end_s, half) {
            self.lockstep_segment(t, seg_end, half_index, &mut x)?;
            t = seg_end;
        }
        let mut out = [[0.0; 6]; LANES];
        for (l, o) in out.iter_mut().enumerate() {
            *o = x.map(|v| v.lane(l));
        }
        Some(out)
    }

    /// [`Simulator::integrate_segment`]'s steps from `ta0` to `seg_end` in four lanes.
    fn lockstep_segment(&self, ta0: f64, seg_end: f64, half_index: i64, x: &mut X4) -> Option<()> {
        let ctx = &self.ctx;
        let model = &ctx.model;
        let mut grid = SegmentSteps::new(ctx, ta0, seg_end, half_index);
        let limit = ctx.config.divergence_limit_rad;
        let min_len = model.options.spring_min_length_m;
        let mut shortest = [(); LANES].map(|_| vec![f64::NEG_INFINITY; self.device.rods.len()]);
        let mut stages = SegmentStages::new(&self.device);
        for k in 0..grid.steps() {
            let (ta, tb, samples) = grid.step(k);
            let st = stages.step(self, ta, tb, samples);
            let x1 = self.rk4_lanes(st, ta, tb, x).ok()?;
            for (l, sh) in shortest.iter_mut().enumerate() {
                let (ya, yb) = (x.map(|v| v.lane(l)), x1.map(|v| v.lane(l)));
                if yb.iter().any(|v| !v.is_finite()) {
                    return None;
                }
                let ip = StepInterpolant::new(&ya, &yb, &samples[0], &samples[2]);
                if step_check::first_event(&self.device, &ip, limit, min_len, sh).is_some() {
                    return None;
                }
            }
            *x = x1;
        }
        Some(())
    }

    /// [`Simulator::rk4`] on (q, q̇) in four lanes at the stage instants `st` (start, middle,
    /// end) (the objective's quadratures left out: the cycle map needs the state only).
    fn rk4_lanes(&self, st: [&Stage; 3], ta: f64, tb: f64, x: &X4) -> Result<X4, ModelError> {
        let h = tb - ta;
        let add = |y: &X4, k: &X4, c: f64| {
            let mut o = *y;
            for (oi, ki) in o.iter_mut().zip(k) {
                *oi += *ki * c;
            }
            o
        };
        let k1 = self.deriv_lanes(st[0], x, self.ctx.model.options.spring_min_length_m)?;
        let k2 = self.deriv_lanes(st[1], &add(x, &k1, 0.5 * h), 0.0)?;
        let k3 = self.deriv_lanes(st[1], &add(x, &k2, 0.5 * h), 0.0)?;
        let k4 = self.deriv_lanes(st[2], &add(x, &k3, h), 0.0)?;
        let mut o = *x;
        let c = h / 6.0;
        for i in 0..6 {
            o[i] += (k1[i] + (k2[i] + k3[i]) * 2.0 + k4[i]) * c;
        }
        Ok(o)
    }

    /// (q̇, q̈) at the stage instant `st` in four lanes, springs shorter than `min_length_m`
    /// (m) collapsed.
    #[inline]
    fn deriv_lanes(&self, st: &Stage, x: &X4, min_length_m: f64) -> Result<X4, ModelError> {
        let q = Vector3::new(x[0], x[1], x[2]);
        let qd = Vector3::new(x[3], x[4], x[5]);
        let qdd =
            self.ctx
                .model
                .forward_at(&st.inst, &q, &qd, &st.tau_n, self.f_ext_n, min_length_m)?;
        Ok([qd.x, qd.y, qd.z, qdd.x, qdd.y, qdd.z])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Design, Model};
    use crate::sim::context::SimContext;
    use crate::sim::SimConfig;
    use std::sync::Arc;

    /// The plain run: a copy set to `x`, advanced one stride.
    fn plain(sim: &Simulator, x: &[f64; 6]) -> Result<[f64; 6], ModelError> {
        let mut s = sim.clone();
        s.set_state(
            Vector3::new(x[0], x[1], x[2]),
            Vector3::new(x[3], x[4], x[5]),
        );
        s.advance_to(sim.time() + sim.model().period())?;
        Ok(s.state6())
    }

    /// Four start states around the simulator's: the reference and three perturbations of
    /// different components and sizes (rad, rad/s).
    fn starts(sim: &Simulator) -> [[f64; 6]; LANES] {
        let x = sim.state6();
        let mut s = [x; LANES];
        s[1][0] += 1e-3;
        s[2][1] -= 2e-2;
        s[2][4] += 0.1;
        s[3][2] += 5e-3;
        s[3][3] -= 0.05;
        s
    }

    /// Lane i of the lockstep cycle (not its fallback) is the plain `f64` cycle from start i,
    /// bit for bit: undamped and damped designs, tabulated samples and samples on the fly,
    /// a start on a stance switch and one between switches.
    #[test]
    fn each_lane_is_the_plain_cycle_bit_for_bit() {
        let tabulated = SimContext::default_context();
        let on_the_fly =
            SimContext::new(Model::default_model(), SimConfig::default(), false).unwrap();
        let mut damped = Design::table2();
        for r in &mut damped.rods {
            r.c_n_s_per_m = 30.0;
        }
        let cases: [(&Arc<SimContext>, Design, f64, f64); 4] = [
            (&tabulated, Design::table2(), 0.0, 0.0),
            (&tabulated, damped.clone(), 0.6, 0.0),
            (&on_the_fly, Design::table2(), 0.3, 0.0),
            (&tabulated, damped, 0.3, 0.3),
        ];
        for (ctx, design, ability, t0) in cases {
            let sim = Simulator::new((*ctx).clone(), &design, ability, t0).unwrap();
            let x = starts(&sim);
            let t_end = t0 + sim.model().period();
            let ends = sim
                .lockstep_to(t_end, &x)
                .expect("no lane fails near the reference");
            for l in 0..LANES {
                let p = plain(&sim, &x[l]).unwrap();
                assert_eq!(ends[l].map(f64::to_bits), p.map(f64::to_bits), "lane {l}");
                assert_ne!(p, x[l], "a cycle moves the state");
            }
            for l in 1..LANES {
                assert_ne!(ends[l], ends[0], "lanes are independent");
            }
        }
    }

    /// A multiple-shooting segment across a stance switch (0.2 s to 0.9 s, the switch at
    /// T/2 = 0.72 s) in lanes is the plain segment from each start, bit for bit.
    #[test]
    fn a_segment_in_lanes_is_the_plain_segment() {
        let ctx = SimContext::default_context();
        let mut sim = Simulator::new(ctx, &Design::table2(), 0.3, 0.0).unwrap();
        let g = sim.model().gait.sample(0.2);
        sim.start_segment(0.2, g.q_d, g.qd_d).unwrap();
        let x = starts(&sim);
        assert!(sim.lockstep_to(0.9, &x).is_some());
        let got = sim.advance_lanes_to(0.9, x);
        for l in 0..LANES {
            let mut s = sim.clone();
            s.start_segment(
                0.2,
                Vector3::from_row_slice(&x[l][..3]),
                Vector3::from_row_slice(&x[l][3..]),
            )
            .unwrap();
            s.advance_to(0.9).unwrap();
            assert_eq!(s.time(), 0.9);
            assert_eq!(
                got[l].as_ref().unwrap().map(f64::to_bits),
                s.state6().map(f64::to_bits)
            );
        }
        // A target behind the current time is the plain run's error in every lane.
        for r in sim.advance_lanes_to(0.1, x) {
            assert!(matches!(r, Err(ModelError::TimeBackwards { .. })), "{r:?}");
        }
    }

    /// A lane that diverges makes the lockstep run give up; the public map then returns,
    /// per lane, the plain run's result or error, and leaves the simulator as it was.
    #[test]
    fn a_failing_lane_gets_the_plain_error_and_the_others_their_states() {
        let ctx = SimContext::default_context();
        let sim = Simulator::new(ctx, &Design::table2(), 0.0, 0.0).unwrap();
        let mut x = starts(&sim);
        x[2][4] += 40.0; // θ̇ + 40 rad/s: θ leaves the 60° limit within the stride.
        let t_end = sim.time() + sim.model().period();
        assert!(sim.lockstep_to(t_end, &x).is_none());
        let before = sim.snapshot();
        let got = sim.run_cycle_lanes(x);
        assert_eq!(sim.snapshot(), before);
        for l in 0..LANES {
            match (&got[l], plain(&sim, &x[l])) {
                (Ok(a), Ok(b)) => assert_eq!(*a, b, "lane {l}"),
                (Err(a), Err(b)) => {
                    assert_eq!(l, 2);
                    assert_eq!(a.to_string(), b.to_string());
                    assert!(matches!(a, ModelError::Diverged { .. }), "{a}");
                }
                (a, b) => panic!("lane {l}: {a:?} vs {b:?}"),
            }
        }
        assert!(got[2].is_err() && got.iter().filter(|r| r.is_ok()).count() == 3);
    }
}
