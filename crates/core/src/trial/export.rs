//! A motion as an OpenSim Storage file in the gait2392 coordinate names and conventions
//! (degrees, `inDegrees=yes`): the pelvis angles (ψ, θ, φ) mapped back through the zero
//! posture R̄ (the trial's, identity for the embedded reference), the pelvis frame's origin
//! from the COM (minus the gait2392 COM offset, plus the trial's mean position or a standing
//! height), and the prescribed legs (the reference's leg curves over the whole cycle).

use super::convention::{
    ground_to_model, opensim_hip_of_model, opensim_pelvis, opensim_pelvis_of_model,
};
use super::reference::{LEG_COLUMNS, PELVIS_COLUMNS, PELVIS_COM_OFFSET_M};
use super::storage::Storage;
use crate::case::Case;
use crate::model::kinematics::Side;
use crate::model::subject::REFERENCE_HEIGHT_M;
use crate::model::Model;
use crate::sim::Outputs;
use nalgebra::{Matrix3, Vector3};

/// The column labels of an exported motion: `time`, the pelvis's six, each leg's four.
pub fn labels() -> Vec<&'static str> {
    std::iter::once("time")
        .chain(PELVIS_COLUMNS)
        .chain(LEG_COLUMNS.iter().flatten().copied())
        .collect()
}

/// One row of the motion at time `t_s` (s) with pelvis angles `q` (rad): the labels'
/// values, angles in degrees, translations in m.
pub fn motion_row(model: &Model, case: &Case, t_s: f64, q: &Vector3<f64>) -> Vec<f64> {
    let src = case.reference.as_ref().and_then(|r| r.source.as_ref());
    let r_bar = src.map_or_else(Matrix3::identity, |s| {
        Matrix3::from_fn(|i, j| s.zero_posture[i][j])
    });
    let sh = model.subject.height_m / REFERENCE_HEIGHT_M;
    let base = src.map_or_else(
        || {
            // No trial: the hip centres a leg length above the ankles' height.
            Vector3::new(0.0, model.subject.leg_length_m() + 0.0661 * sh, 0.0)
        },
        |s| Vector3::from(s.mean_pelvis_position_m),
    );
    let g = model.gait.sample(t_s);
    let os = opensim_pelvis_of_model(&r_bar, q);
    let r_os = opensim_pelvis(os.x, os.y, os.z);
    let com_os = ground_to_model().transpose() * g.r_g;
    let origin = base + com_os - r_os * Vector3::from(PELVIS_COM_OFFSET_M) * sh;
    let mut row = vec![
        t_s,
        os.x.to_degrees(),
        os.y.to_degrees(),
        os.z.to_degrees(),
        origin.x,
        origin.y,
        origin.z,
    ];
    for (side, leg) in [(Side::Right, g.right), (Side::Left, g.left)] {
        let (f, a, r) = opensim_hip_of_model(&r_bar, side, leg.flexion.p, leg.adduction.p);
        row.extend([
            f.to_degrees(),
            a.to_degrees(),
            r.to_degrees(),
            -leg.knee.p.to_degrees(),
        ]);
    }
    row
}

/// The header facts of an exported motion: the zero posture R̄ it was mapped through (and
/// where it came from) and the coordinates the model does not move.
pub fn motion_facts(case: &Case) -> Vec<(&'static str, String)> {
    let src = case.reference.as_ref().and_then(|r| r.source.as_ref());
    let r_bar = src.map_or_else(Matrix3::identity, |s| {
        Matrix3::from_fn(|i, j| s.zero_posture[i][j])
    });
    let rows: Vec<String> = (0..3)
        .map(|i| format!("{} {} {}", r_bar[(i, 0)], r_bar[(i, 1)], r_bar[(i, 2)]))
        .collect();
    vec![
        (
            "zero_posture",
            format!(
                "{} (R̄ rows, N frame: the model's angles are those of C·R_os·Cᵀ·R̄ᵀ; {})",
                rows.join("; "),
                src.map_or(
                    "identity: the embedded Fukuchi 2018 mean".to_string(),
                    |s| { format!("the mean posture of the trial {}", s.file) }
                )
            ),
        ),
        (
            "not_moved",
            concat!(
                "hip_rotation_r hip_rotation_l carry no data (the model's hip has flexion and ",
                "adduction only; they only re-express R̄, 0 when R̄ is the identity); ankle, ",
                "subtalar, mtp and lumbar coordinates are not written (the model has none)"
            )
            .to_string(),
        ),
    ]
}

/// The Storage text of a run's recorded outputs.
pub fn motion_text(model: &Model, case: &Case, rows: &[Outputs]) -> String {
    let data: Vec<Vec<f64>> = rows
        .iter()
        .map(|o| motion_row(model, case, o.t, &o.q))
        .collect();
    Storage::to_text_with(
        "pelvic-assist simulation",
        true,
        &motion_facts(case),
        &labels(),
        &data,
    )
}
