//! From OpenSim's conventions (gait2354/2392 models) to the model's (docs/MODEL.md §1), through the
//! rotation matrices of both, never by guessing signs (`data/raw/opensim/README.md`).
//!
//! OpenSim ground: X forward, Y up, Z right. The pelvis joint turns about body-fixed Z
//! (`pelvis_tilt`), X (`pelvis_list`), Y (`pelvis_rotation`): R_os = Rz·Rx·Ry. The model's N:
//! X right, Y forward, Z up, so C (OpenSim ground → N) sends X_os → Y, Y_os → Z, Z_os → X.
//! The model's zero posture is the mean pelvis posture of the reference stride:
//! R̄ = the rotation nearest (Frobenius, via SVD) to the mean of C·R_os·Cᵀ, and the model's
//! R(t) = C·R_os(t)·Cᵀ·R̄ᵀ, whose Rz·Ry·Rx angles are (ψ, θ, φ).
//! Hips turn about Z (flexion), X (adduction), Y (rotation) of the pelvis frame; gait2392's
//! left hip has its adduction and rotation axes mirrored (−X, −Y), so + is adduction and
//! internal rotation on both sides. The model's thigh, relative to its pelvis, is
//! R̄·C·R_hip·Cᵀ = Rx(f)·Ry(σγ)·Rz(·) (σ = +1 right, −1 left); the knee angle turns the shank
//! about the femur's Z and is negative in flexion, so the knee flexion is κ = −knee_angle.

use crate::model::kinematics::{rot_x, rot_y, rot_z, Side};
use nalgebra::{Matrix3, Vector3};

/// C: OpenSim ground coordinates → the model's N coordinates (a proper rotation).
pub fn ground_to_model() -> Matrix3<f64> {
    Matrix3::new(0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0)
}

/// The pelvis orientation in OpenSim ground from tilt, list, rotation (rad): Rz·Rx·Ry.
pub fn opensim_pelvis(tilt: f64, list: f64, rotation: f64) -> Matrix3<f64> {
    rot_z(tilt) * rot_x(list) * rot_y(rotation)
}

/// The hip's rotation of the femur in the OpenSim pelvis frame from flexion, adduction,
/// rotation (rad): Rz(f)·Rx(σ·add)·Ry(σ·rot) (the left hip's mirrored axes).
pub fn opensim_hip(side: Side, flexion: f64, adduction: f64, rotation: f64) -> Matrix3<f64> {
    let s = side.sign();
    rot_z(flexion) * rot_x(s * adduction) * rot_y(s * rotation)
}

/// A matrix expressed in OpenSim axes, expressed in the model's: C·M·Cᵀ.
pub fn to_model_axes(m: &Matrix3<f64>) -> Matrix3<f64> {
    let c = ground_to_model();
    c * m * c.transpose()
}

/// The rotation nearest to `m` in the Frobenius norm (its polar factor, via SVD, with the
/// determinant forced to +1).
pub fn nearest_rotation(m: &Matrix3<f64>) -> Matrix3<f64> {
    let svd = m.svd(true, true);
    let (u, vt) = (
        svd.u.expect("SVD asked for U"),
        svd.v_t.expect("SVD asked for Vᵀ"),
    );
    let d = (u * vt).determinant().signum();
    u * Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, d)) * vt
}

/// (ψ, θ, φ) (rad) of R = Rz(ψ)·Ry(θ)·Rx(φ).
pub fn zyx_angles(r: &Matrix3<f64>) -> Vector3<f64> {
    Vector3::new(
        r[(1, 0)].atan2(r[(0, 0)]),
        (-r[(2, 0)]).clamp(-1.0, 1.0).asin(),
        r[(2, 1)].atan2(r[(2, 2)]),
    )
}

/// (a, b, c) (rad) of R = Rx(a)·Ry(b)·Rz(c).
pub fn xyz_angles(r: &Matrix3<f64>) -> Vector3<f64> {
    Vector3::new(
        (-r[(1, 2)]).atan2(r[(2, 2)]),
        r[(0, 2)].clamp(-1.0, 1.0).asin(),
        (-r[(0, 1)]).atan2(r[(0, 0)]),
    )
}

/// The model's hip flexion f and adduction γ (rad) of one leg from the OpenSim hip angles
/// (rad), with the zero posture `r_bar` (R̄).
pub fn model_hip(
    r_bar: &Matrix3<f64>,
    side: Side,
    flexion: f64,
    adduction: f64,
    rotation: f64,
) -> (f64, f64) {
    let rel = r_bar * to_model_axes(&opensim_hip(side, flexion, adduction, rotation));
    let a = xyz_angles(&rel);
    (a.x, side.sign() * a.y)
}

/// The inverse of [`model_hip`] for a thigh without long-axis rotation in the model's pelvis:
/// OpenSim hip flexion, adduction and rotation (rad) that give the model's f, γ for the zero
/// posture `r_bar`.
pub fn opensim_hip_of_model(
    r_bar: &Matrix3<f64>,
    side: Side,
    f: f64,
    gamma: f64,
) -> (f64, f64, f64) {
    let s = side.sign();
    let c = ground_to_model();
    let hip_os = c.transpose() * r_bar.transpose() * rot_x(f) * rot_y(s * gamma) * c;
    // hip_os = Rz(flex)·Rx(σ add)·Ry(σ rot): Rz·Rx·Ry angles.
    let flex = (-hip_os[(0, 1)]).atan2(hip_os[(1, 1)]);
    let add = hip_os[(2, 1)].clamp(-1.0, 1.0).asin();
    let rot = (-hip_os[(2, 0)]).atan2(hip_os[(2, 2)]);
    (flex, s * add, s * rot)
}

/// The OpenSim pelvis angles (tilt, list, rotation) (rad) of the model's (ψ, θ, φ) for the zero
/// posture `r_bar`: the inverse of the mapping above.
pub fn opensim_pelvis_of_model(r_bar: &Matrix3<f64>, q: &Vector3<f64>) -> Vector3<f64> {
    let c = ground_to_model();
    let r = crate::model::kinematics::rotation(q);
    let r_os = c.transpose() * r * r_bar * c;
    // r_os = Rz(tilt)·Rx(list)·Ry(rot).
    Vector3::new(
        (-r_os[(0, 1)]).atan2(r_os[(1, 1)]),
        r_os[(2, 1)].clamp(-1.0, 1.0).asin(),
        (-r_os[(2, 0)]).atan2(r_os[(2, 2)]),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::kinematics::rotation;

    #[test]
    fn c_is_a_proper_rotation_taking_forward_up_right_to_the_models_axes() {
        let c = ground_to_model();
        assert!((c.determinant() - 1.0).abs() < 1e-15);
        assert_eq!(c * Vector3::x(), Vector3::y()); // forward
        assert_eq!(c * Vector3::y(), Vector3::z()); // up
        assert_eq!(c * Vector3::z(), Vector3::x()); // right
    }

    #[test]
    fn each_pelvis_angle_alone_has_the_models_meaning() {
        let a = 0.1;
        let id = Matrix3::identity();
        let q = |tilt, list, rot| zyx_angles(&to_model_axes(&opensim_pelvis(tilt, list, rot)));
        // Tilt about the right-pointing axis: the front rises = posterior = the model's +φ.
        let r = to_model_axes(&opensim_pelvis(a, 0.0, 0.0));
        assert!((r * Vector3::y()).z > 0.0);
        assert!((q(a, 0.0, 0.0) - Vector3::new(0.0, 0.0, a)).norm() < 1e-15);
        // List about the forward axis: the right side drops = the model's +θ.
        let r = to_model_axes(&opensim_pelvis(0.0, a, 0.0));
        assert!((r * Vector3::x()).z < 0.0);
        assert!((q(0.0, a, 0.0) - Vector3::new(0.0, a, 0.0)).norm() < 1e-15);
        // Rotation about up: the right side moves forward = the model's +ψ.
        let r = to_model_axes(&opensim_pelvis(0.0, 0.0, a));
        assert!((r * Vector3::x()).y > 0.0);
        assert!((q(0.0, 0.0, a) - Vector3::new(a, 0.0, 0.0)).norm() < 1e-15);
        // Right hip: flexion moves the knee forward, adduction towards the midline; left
        // adduction (mirrored axis) too.
        let knee = |side, f, ad| to_model_axes(&opensim_hip(side, f, ad, 0.0)) * -Vector3::z();
        assert!(knee(Side::Right, a, 0.0).y > 0.0);
        assert!(knee(Side::Right, 0.0, a).x < 0.0);
        assert!(knee(Side::Left, 0.0, a).x > 0.0);
        assert_eq!(model_hip(&id, Side::Left, 0.2, 0.1, 0.3).0, 0.2);
        assert!((model_hip(&id, Side::Left, 0.2, 0.1, 0.0).1 - 0.1).abs() < 1e-15);
    }

    #[test]
    fn the_inverse_maps_return_the_angles() {
        let r_bar = nearest_rotation(&(rotation(&Vector3::new(0.05, -0.03, 0.08)) * 1.01));
        let q = Vector3::new(0.06, -0.04, 0.02);
        let os = opensim_pelvis_of_model(&r_bar, &q);
        let back =
            zyx_angles(&(to_model_axes(&opensim_pelvis(os.x, os.y, os.z)) * r_bar.transpose()));
        assert!((back - q).norm() < 1e-14, "{back} vs {q}");
        for side in [Side::Right, Side::Left] {
            let (fl, ad, ro) = opensim_hip_of_model(&r_bar, side, 0.4, -0.05);
            let (f, g) = model_hip(&r_bar, side, fl, ad, ro);
            assert!(
                (f - 0.4).abs() < 1e-14 && (g + 0.05).abs() < 1e-14,
                "{f} {g}"
            );
        }
        let m = rotation(&Vector3::new(0.3, 0.2, -0.1));
        assert!((nearest_rotation(&(m * 2.0)) - m).norm() < 1e-14);
    }
}
