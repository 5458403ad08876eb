//! Trajectory CSV: one row per output instant, SI units (seconds, radians, N, N·m, m).

use crate::sim::Outputs;
use std::fmt::Write;

/// Column names of [`trajectory_csv`] for `rods` springs.
pub fn header(rods: usize) -> Vec<String> {
    let mut h: Vec<String> = [
        "time",
        "psi",
        "theta",
        "phi",
        "psi_d",
        "theta_d",
        "phi_d",
        "psi_dot",
        "theta_dot",
        "phi_dot",
        "psi_d_dot",
        "theta_d_dot",
        "phi_d_dot",
        "stance",
        "objective",
        "tau_patient_x",
        "tau_patient_y",
        "tau_patient_z",
        "tau_needed_x",
        "tau_needed_y",
        "tau_needed_z",
        "device_moment_x",
        "device_moment_y",
        "device_moment_z",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    for i in 1..=rods {
        h.push(format!("spring{i}_length"));
        h.push(format!("spring{i}_tension"));
    }
    for s in [
        "hip_force_x",
        "hip_force_y",
        "hip_force_z",
        "ground_reaction_x",
        "ground_reaction_y",
        "ground_reaction_z",
        "stance_knee",
        "stance_ankle_x",
        "stance_ankle_y",
        "stance_hip_flexion",
        "stance_hip_adduction",
        "stance_hip_rotation",
        "reach_ratio",
    ] {
        h.push(s.to_string());
    }
    h
}

/// The CSV text (header row first). Units: `time` s; angles rad; rates rad/s; `stance` 1 = right,
/// 2 = left; torques N·m (N frame); forces N; lengths m; `reach_ratio` hip–ankle distance over
/// leg length.
pub fn trajectory_csv(rows: &[Outputs]) -> String {
    let rods = rows.first().map(|o| o.springs.len()).unwrap_or(0);
    let mut s = header(rods).join(",");
    s.push('\n');
    for o in rows {
        let stance = o.stance.number();
        let mut v: Vec<f64> = vec![o.t];
        v.extend(o.q.iter());
        v.extend(o.q_d.iter());
        v.extend(o.qd.iter());
        v.extend(o.qd_d.iter());
        v.push(stance as f64);
        v.push(o.objective);
        v.extend(o.tau_patient_n.iter());
        v.extend(o.tau_needed_n.iter());
        v.extend(o.device_moment_n.iter());
        for sp in &o.springs {
            v.push(sp.length_m);
            v.push(sp.tension_n);
        }
        v.extend(o.hip_force_n.iter());
        v.extend(o.ground_reaction_n.iter());
        v.push(o.stance_knee_rad);
        v.extend(o.stance_ankle_rad.iter());
        v.extend(o.stance_hip_rad.iter());
        v.push(o.reach_ratio);
        for (i, x) in v.iter().enumerate() {
            if i > 0 {
                s.push(',');
            }
            if i == 13 {
                let _ = write!(s, "{}", *x as i32);
            } else {
                let _ = write!(s, "{:e}", x);
            }
        }
        s.push('\n');
    }
    s
}
