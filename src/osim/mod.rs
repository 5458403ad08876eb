//! The designed device as an OpenSim 4 model (docs/OPENSIM.md), written with quick-xml:
//!
//! * [`standalone`]: system S of docs/MODEL.md §2 on its own: the pelvis (the upper body as the
//!   model treats it: a weight at G, or a point mass at G with `--upper-body-inertia`), the
//!   rods' point masses on weld joints, the springs (a `PointToPointSpring`, or an
//!   `ExpressionBasedPointToPointForce` `k*(d-L0)+c*ddot` for a damped or pulley rod), the
//!   body-weight support (a `PrescribedForce` at G), gravity, both legs (thigh, shank, foot
//!   point) on the model's hip (flexion, then adduction) and knee axes. G's translation and the
//!   legs' coordinates are prescribed (natural cubic splines through the gait reference sampled
//!   at T/200); the pelvis rotation (ψ, θ, φ) is free.
//! * [`into_model`] ([`into`]): the device added to a user's gait2354/2392-style model.
//!
//! **The one frame mapping.** OpenSim ground has X forward, Y up, Z right; the model's N has X
//! right, Y forward, Z up. C = `pelvic_core::trial::convention::ground_to_model` takes OpenSim
//! coordinates to N (X_os → Y, Y_os → Z, Z_os → X), so a vector of N is written to OpenSim as
//! Cᵀ·v = (v_y, v_z, v_x), and the pelvis rotation R = Rz(ψ)·Ry(θ)·Rx(φ) of N becomes
//! Cᵀ·R·C = Ry(ψ)·Rx(θ)·Rz(φ) about OpenSim's body-fixed axes, the stand-alone model's joint.
//!
//! What it may import: `pelvic_core`, quick-xml; nothing else of the application.

pub mod into;
pub mod xml;

use nalgebra::Vector3;
use pelvic_core::case::Case;
use pelvic_core::model::dynamics::Device;
use pelvic_core::model::{Design, Model};
use pelvic_core::trial::convention::ground_to_model;
pub use xml::El;
use xml::{num, vec3};

pub use into::into_model;

/// Errors of the OpenSim export.
#[derive(Debug, thiserror::Error)]
pub enum OsimError {
    /// The user's model is not XML we can read.
    #[error("the model is not readable XML: {0}")]
    Xml(String),
    /// The user's model has no body named `pelvis`.
    #[error("the model has no body named `pelvis` (a gait2354/2392-style model is needed)")]
    NoPelvis,
    /// The user's model lacks a set the device is added to.
    #[error("the model has no <{0}> with <objects> to add the device to")]
    NoSet(&'static str),
    /// A name the device would take is already in the user's model.
    #[error("the model already has a component named `{0}`, a name the device would take")]
    NameTaken(String),
    /// The stand-alone model's spline span.
    #[error("--cycles {0}: the prescribed splines span 1 to 100 strides")]
    Cycles(usize),
    /// `--into` needs the trial's zero posture.
    #[error("--into needs the trial, --gait GAIT.json (from `pelvic-assist gait --out`) or --gait IK.mot with --grf: its zero posture R̄ places the device on the model's pelvis")]
    NoZeroPosture,
}

/// Output samples per stride of the prescribed splines (the CLI's output grid, T/200).
pub const SAMPLES_PER_CYCLE: usize = 200;

/// N coordinates → OpenSim ground coordinates: Cᵀ·v.
pub fn to_opensim(v: &Vector3<f64>) -> [f64; 3] {
    let w = ground_to_model().transpose() * v;
    [w.x, w.y, w.z]
}

/// A diagonal inertia given in the model's P axes (I_xx, I_yy, I_zz) in OpenSim body axes
/// (x forward, y up, z right): (I_yy, I_zz, I_xx), as OpenSim's six numbers.
fn inertia_os(p: [f64; 3]) -> String {
    format!("{} {} {} 0 0 0", num(p[1]), num(p[2]), num(p[0]))
}

/// A `Body` with mass (kg), mass centre (m, body frame) and inertia text (kg·m²).
pub fn body(name: &str, mass_kg: f64, com_m: [f64; 3], inertia: &str) -> El {
    El::named("Body", name)
        .kid(El::text("mass", num(mass_kg)))
        .kid(El::text("mass_center", vec3(com_m)))
        .kid(El::text("inertia", inertia))
}

/// A `PhysicalOffsetFrame` `name` on `parent` (a path) at `translation_m`.
fn offset_frame(name: &str, parent: &str, translation_m: [f64; 3]) -> El {
    El::named("PhysicalOffsetFrame", name)
        .kid(El::text("socket_parent", parent))
        .kid(El::text("translation", vec3(translation_m)))
        .kid(El::text("orientation", "0 0 0"))
}

/// A joint's two sockets, to its own frames ([`frames`]).
fn joint_frames(joint: El) -> El {
    joint
        .kid(El::text("socket_parent_frame", "parent_offset"))
        .kid(El::text("socket_child_frame", "child_offset"))
}

/// A joint's two frames: the parent's at `at_m` on `parent`, the child's at its origin.
fn frames(parent: &str, at_m: [f64; 3], child: &str) -> El {
    El::new("frames")
        .kid(offset_frame("parent_offset", parent, at_m))
        .kid(offset_frame("child_offset", child, [0.0; 3]))
}

/// A `WeldJoint` `name` holding `child` (a path) at `at_m` on `parent`.
pub fn weld_joint(name: &str, parent: &str, at_m: [f64; 3], child: &str) -> El {
    joint_frames(El::named("WeldJoint", name)).kid(frames(parent, at_m, child))
}

/// A coordinate's prescribed motion: sample times (s) and values (rad or m).
pub struct Prescribed<'a> {
    /// Sample times (s).
    pub times_s: &'a [f64],
    /// Values at the times.
    pub values: Vec<f64>,
}

/// A `Coordinate` with its default value and speed; prescribed by a natural cubic spline
/// (`SimmSpline`) through `prescribed` when given.
fn coordinate(
    name: &str,
    default: f64,
    speed: f64,
    range: [f64; 2],
    prescribed: Option<Prescribed>,
) -> El {
    let mut c = El::named("Coordinate", name)
        .kid(El::text("default_value", num(default)))
        .kid(El::text("default_speed_value", num(speed)))
        .kid(El::text(
            "range",
            format!("{} {}", num(range[0]), num(range[1])),
        ))
        .kid(El::text("clamped", "false"))
        .kid(El::text("locked", "false"));
    match prescribed {
        Some(p) => {
            let list = |v: &[f64]| v.iter().map(|x| num(*x)).collect::<Vec<_>>().join(" ");
            c = c
                .kid(
                    El::new("prescribed_function").kid(
                        El::named("SimmSpline", &format!("{name}_reference"))
                            .kid(El::text("x", list(p.times_s)))
                            .kid(El::text("y", list(&p.values))),
                    ),
                )
                .kid(El::text("prescribed", "true"));
        }
        None => c = c.kid(El::text("prescribed", "false")),
    }
    c
}

/// One `TransformAxis` of a `CustomJoint`: its coordinate (if any) and axis.
fn transform_axis(name: &str, coord: Option<&str>, axis: [f64; 3]) -> El {
    let mut e = El::named("TransformAxis", name)
        .kid(El::text("coordinates", coord.unwrap_or("")))
        .kid(El::text("axis", vec3(axis)));
    if coord.is_some() {
        e = e.kid(El::named("LinearFunction", "function").kid(El::text("coefficients", "1 0")));
    }
    e
}

/// A `CustomJoint`: `coords` its coordinates, `axes` its six transform axes (rotation1..3,
/// translation1..3) with the coordinate each follows.
fn custom_joint(
    name: &str,
    parent: &str,
    at_m: [f64; 3],
    child: &str,
    coords: Vec<El>,
    axes: [(Option<&str>, [f64; 3]); 6],
) -> El {
    let names = [
        "rotation1",
        "rotation2",
        "rotation3",
        "translation1",
        "translation2",
        "translation3",
    ];
    joint_frames(El::named("CustomJoint", name))
        .kid(El::new("coordinates").kids(coords))
        .kid(frames(parent, at_m, child))
        .kid(
            El::new("SpatialTransform").kids(
                names
                    .iter()
                    .zip(axes)
                    .map(|(n, (c, a))| transform_axis(n, c, a)),
            ),
        )
}

/// The name of rod `i`'s (1-based) point-mass body, weld joint and spring.
pub fn rod_names(i: usize) -> [String; 3] {
    [
        format!("device_rod{i}_mass"),
        format!("device_rod{i}_weld"),
        format!("device_rod{i}_spring"),
    ]
}

/// The rods of the device, for both the stand-alone model and `--into`: for rod i, the point
/// mass welded to the pelvis (body path `pelvis_path`) at d_m·u_i and the spring (and damper) from
/// its anchor on `anchor_body` (name, path) to d_s·u_i. `on_pelvis` maps a point of the pelvis
/// frame P (m) into the OpenSim pelvis body's frame, `on_anchor_body` a point of N (m) into
/// `anchor_body`'s. Returns the bodies, joints and forces.
pub fn rod_components(
    design: &Design,
    device: &Device,
    pelvis_path: &str,
    anchor_body: (&str, &str),
    on_pelvis: impl Fn(&Vector3<f64>) -> [f64; 3],
    on_anchor_body: impl Fn(&Vector3<f64>) -> [f64; 3],
) -> [Vec<El>; 3] {
    let (mut bodies, mut joints, mut forces) = (Vec::new(), Vec::new(), Vec::new());
    for (i, (r, rod)) in design.rods.iter().zip(&device.rods).enumerate() {
        let [mass, weld, spring_name] = rod_names(i + 1);
        let u = Vector3::new(r.beta_rad.cos(), r.beta_rad.sin(), 0.0);
        bodies.push(body(&mass, r.m_kg, [0.0; 3], "0 0 0 0 0 0"));
        joints.push(weld_joint(
            &weld,
            pelvis_path,
            on_pelvis(&(u * r.d_m_m)),
            &format!("/bodyset/{mass}"),
        ));
        forces.push(spring(
            &spring_name,
            anchor_body,
            on_anchor_body(&rod.anchor_n),
            ("pelvis", pelvis_path),
            on_pelvis(&rod.attach_p),
            rod.k,
            rod.l0,
            rod.c,
        ));
    }
    [bodies, joints, forces]
}

/// The support force's name.
pub const SUPPORT: &str = "device_support";

/// A spring (with its damper) from `p1_m` on `body1` to `p2_m` on `body2` (body names, and
/// their paths for the sockets): a `PointToPointSpring` when the rod has no damper and
/// L0 ≥ 0, else an `ExpressionBasedPointToPointForce` of tension k·(d − L0) + c·ḋ.
#[allow(clippy::too_many_arguments)]
pub fn spring(
    name: &str,
    body1: (&str, &str),
    p1_m: [f64; 3],
    body2: (&str, &str),
    p2_m: [f64; 3],
    k_n_per_m: f64,
    l0_m: f64,
    c_n_s_per_m: f64,
) -> El {
    if c_n_s_per_m == 0.0 && l0_m >= 0.0 {
        El::named("PointToPointSpring", name)
            .kid(El::text("socket_body1", body1.1))
            .kid(El::text("socket_body2", body2.1))
            .kid(El::text("point1", vec3(p1_m)))
            .kid(El::text("point2", vec3(p2_m)))
            .kid(El::text("stiffness", num(k_n_per_m)))
            .kid(El::text("rest_length", num(l0_m)))
    } else {
        El::named("ExpressionBasedPointToPointForce", name)
            .kid(El::text("body1", body1.0))
            .kid(El::text("body2", body2.0))
            .kid(El::text("point1", vec3(p1_m)))
            .kid(El::text("point2", vec3(p2_m)))
            .kid(El::text(
                "expression",
                format!(
                    "{}*(d-({}))+{}*ddot",
                    num(k_n_per_m),
                    num(l0_m),
                    num(c_n_s_per_m)
                ),
            ))
    }
}

/// A constant `PrescribedForce` `force_n` (ground axes) at `point_m` of `frame` (a path).
pub fn constant_force(name: &str, frame: &str, force_n: [f64; 3], point_m: [f64; 3]) -> El {
    let constants = |v: [f64; 3]| {
        El::new("objects").kids(
            v.iter()
                .map(|x| El::new("Constant").kid(El::text("value", num(*x)))),
        )
    };
    El::named("PrescribedForce", name)
        .kid(El::text("socket_frame", frame))
        .kid(El::text("pointIsGlobal", "false"))
        .kid(El::text("forceIsGlobal", "true"))
        .kid(El::named("FunctionSet", "forceFunctions").kid(constants(force_n)))
        .kid(El::named("FunctionSet", "pointFunctions").kid(constants(point_m)))
}

/// The coordinates of the stand-alone model (and of the motions it reads), in order: the
/// pelvis's six, then per leg hip flexion, hip adduction, knee angle (= −κ).
pub const PELVIS_COORDINATES: [&str; 6] = [
    "pelvis_psi",
    "pelvis_theta",
    "pelvis_phi",
    "pelvis_tx",
    "pelvis_ty",
    "pelvis_tz",
];

/// The stand-alone OpenSim model of system S for `design` in `case` (its subject, gait and
/// options), the prescribed splines spanning `cycles` strides from t = 0.
pub fn standalone(
    case: &Case,
    model: &Model,
    design: &Design,
    device: &Device,
    cycles: usize,
) -> String {
    let t_end = model.period() * cycles as f64;
    let n = SAMPLES_PER_CYCLE * cycles;
    let times: Vec<f64> = (0..=n).map(|k| t_end * k as f64 / n as f64).collect();
    let samples: Vec<_> = times.iter().map(|&t| model.gait.sample(t)).collect();
    let g0 = &samples[0];
    let s = &model.subject;
    let g = model.options.gravity_m_s2;
    let pelvis_path = "/bodyset/pelvis";

    let mut bodies = vec![body(
        "pelvis",
        s.pelvis_mass_kg,
        [0.0; 3],
        &inertia_os(s.pelvis_inertia_kgm2),
    )];
    let mut joints = Vec::new();
    let mut forces = Vec::new();

    // The pelvis: rotation free (ψ about Y_os, θ about X_os, φ about Z_os, body-fixed: Cᵀ R C),
    // G's translation prescribed (tx forward = N Y, ty up = N Z, tz right = N X).
    let com = |j: usize| samples.iter().map(|x| x.r_g[j]).collect::<Vec<f64>>();
    let ang = 1.5;
    let coords = vec![
        coordinate(
            PELVIS_COORDINATES[0],
            g0.q_d.x,
            g0.qd_d.x,
            [-ang, ang],
            None,
        ),
        coordinate(
            PELVIS_COORDINATES[1],
            g0.q_d.y,
            g0.qd_d.y,
            [-ang, ang],
            None,
        ),
        coordinate(
            PELVIS_COORDINATES[2],
            g0.q_d.z,
            g0.qd_d.z,
            [-ang, ang],
            None,
        ),
        coordinate(
            PELVIS_COORDINATES[3],
            g0.r_g.y,
            g0.v_g.y,
            [-1.0, 1.0],
            Some(Prescribed {
                times_s: &times,
                values: com(1),
            }),
        ),
        coordinate(
            PELVIS_COORDINATES[4],
            g0.r_g.z,
            g0.v_g.z,
            [-1.0, 1.0],
            Some(Prescribed {
                times_s: &times,
                values: com(2),
            }),
        ),
        coordinate(
            PELVIS_COORDINATES[5],
            g0.r_g.x,
            g0.v_g.x,
            [-1.0, 1.0],
            Some(Prescribed {
                times_s: &times,
                values: com(0),
            }),
        ),
    ];
    let c = PELVIS_COORDINATES;
    joints.push(custom_joint(
        "ground_pelvis",
        "/ground",
        [0.0; 3],
        pelvis_path,
        coords,
        [
            (Some(c[0]), [0.0, 1.0, 0.0]),
            (Some(c[1]), [1.0, 0.0, 0.0]),
            (Some(c[2]), [0.0, 0.0, 1.0]),
            (Some(c[3]), [1.0, 0.0, 0.0]),
            (Some(c[4]), [0.0, 1.0, 0.0]),
            (Some(c[5]), [0.0, 0.0, 1.0]),
        ],
    ));

    // The upper body as the model treats it: its weight at G, or with the inertia option a
    // point mass at G (weight and −m_u·a_G, no moment about G).
    if model.options.upper_body_inertia {
        bodies.push(body(
            "upper_body",
            s.upper_body_mass_kg,
            [0.0; 3],
            "0 0 0 0 0 0",
        ));
        joints.push(weld_joint(
            "upper_body_weld",
            pelvis_path,
            [0.0; 3],
            "/bodyset/upper_body",
        ));
    } else {
        forces.push(constant_force(
            "upper_body_weight",
            pelvis_path,
            [0.0, -s.upper_body_mass_kg * g, 0.0],
            [0.0; 3],
        ));
    }

    // The device: point masses welded at d_m·u_i, springs from ground anchors to d_s·u_i.
    let [rod_bodies, rod_joints, rod_forces] = rod_components(
        design,
        device,
        pelvis_path,
        ("ground", "/ground"),
        to_opensim,
        to_opensim,
    );
    bodies.extend(rod_bodies);
    joints.extend(rod_joints);
    forces.extend(rod_forces);
    forces.push(constant_force(
        SUPPORT,
        pelvis_path,
        [0.0, device.f_g_n, 0.0],
        [0.0; 3],
    ));

    // Both legs: hip (flexion about the pelvis's right axis = Z_os, then adduction about the
    // thigh's forward axis = X_os, mirrored on the left), knee (−κ about Z_os), foot point.
    for (side, suffix) in [
        (pelvic_core::model::kinematics::Side::Right, "r"),
        (pelvic_core::model::kinematics::Side::Left, "l"),
    ] {
        let leg = model.leg(side);
        let (mt, lt, ct, itt, itl) = leg.thigh;
        let (ms, ls, cs, ist, isl) = leg.shank;
        let angles = |k: usize| -> Vec<f64> {
            samples
                .iter()
                .map(|x| {
                    let a = if side == pelvic_core::model::kinematics::Side::Right {
                        &x.right
                    } else {
                        &x.left
                    };
                    [a.flexion.p, a.adduction.p, -a.knee.p][k]
                })
                .collect()
        };
        let a0 = if side == pelvic_core::model::kinematics::Side::Right {
            g0.right
        } else {
            g0.left
        };
        let thigh = format!("thigh_{suffix}");
        let shank = format!("shank_{suffix}");
        let foot = format!("foot_{suffix}");
        bodies.push(body(
            &thigh,
            mt,
            [0.0, -ct * lt, 0.0],
            &format!("{} {} {} 0 0 0", num(itt), num(itl), num(itt)),
        ));
        bodies.push(body(
            &shank,
            ms,
            [0.0, -cs * ls, 0.0],
            &format!("{} {} {} 0 0 0", num(ist), num(isl), num(ist)),
        ));
        bodies.push(body(&foot, leg.foot_mass, [0.0; 3], "0 0 0 0 0 0"));
        let flex = format!("hip_flexion_{suffix}");
        let add = format!("hip_adduction_{suffix}");
        let knee = format!("knee_angle_{suffix}");
        joints.push(custom_joint(
            &format!("hip_{suffix}"),
            pelvis_path,
            to_opensim(&leg.hip),
            &format!("/bodyset/{thigh}"),
            vec![
                coordinate(
                    &flex,
                    a0.flexion.p,
                    a0.flexion.v,
                    [-2.0, 2.0],
                    Some(Prescribed {
                        times_s: &times,
                        values: angles(0),
                    }),
                ),
                coordinate(
                    &add,
                    a0.adduction.p,
                    a0.adduction.v,
                    [-1.0, 1.0],
                    Some(Prescribed {
                        times_s: &times,
                        values: angles(1),
                    }),
                ),
            ],
            [
                (Some(&flex), [0.0, 0.0, 1.0]),
                (Some(&add), [leg.sigma, 0.0, 0.0]),
                (None, [0.0, 1.0, 0.0]),
                (None, [1.0, 0.0, 0.0]),
                (None, [0.0, 1.0, 0.0]),
                (None, [0.0, 0.0, 1.0]),
            ],
        ));
        joints.push(custom_joint(
            &format!("knee_{suffix}"),
            &format!("/bodyset/{thigh}"),
            [0.0, -lt, 0.0],
            &format!("/bodyset/{shank}"),
            vec![coordinate(
                &knee,
                -a0.knee.p,
                -a0.knee.v,
                [-2.5, 0.5],
                Some(Prescribed {
                    times_s: &times,
                    values: angles(2),
                }),
            )],
            [
                (Some(&knee), [0.0, 0.0, 1.0]),
                (None, [1.0, 0.0, 0.0]),
                (None, [0.0, 1.0, 0.0]),
                (None, [1.0, 0.0, 0.0]),
                (None, [0.0, 1.0, 0.0]),
                (None, [0.0, 0.0, 1.0]),
            ],
        ));
        joints.push(weld_joint(
            &format!("ankle_{suffix}"),
            &format!("/bodyset/{shank}"),
            [0.0, -ls, 0.0],
            &format!("/bodyset/{foot}"),
        ));
    }

    let set = |tag: &str, name: &str, objects: Vec<El>| {
        El::named(tag, name).kid(El::new("objects").kids(objects))
    };
    let credits =
        format!(
        "pelvic-assist {} osim: system S of docs/MODEL.md §2 (pelvis with its upper body as the model \
         treats it, the device's point masses and springs, body-weight support, both legs \
         prescribed). Subject {} kg, {} m; stride {} s; gait {}. OpenSim ground = Cᵀ·N: X \
         forward, Y up, Z right; origin at the mean pelvis COM. Pelvis coordinates (ψ, θ, φ) of \
         R = Rz(ψ)·Ry(θ)·Rx(φ) in N; legs in the model's pelvis (knee_angle = −κ). See \
         docs/OPENSIM.md.",
        env!("CARGO_PKG_VERSION"),
        num(s.mass_kg),
        num(s.height_m),
        num(model.period()),
        case.reference
            .as_ref()
            .and_then(|r| r.source.as_ref())
            .map_or("the embedded Fukuchi 2018 mean".to_string(), |src| src.file.clone()),
    );
    let root = El::new("OpenSimDocument").attr("Version", "40000").kid(
        El::named("Model", "pelvic_assist_device")
            .kid(El::text("credits", credits))
            .kid(El::named("Ground", "ground"))
            .kid(El::text("gravity", vec3([0.0, -g, 0.0])))
            .kid(set("BodySet", "bodyset", bodies))
            .kid(set("JointSet", "jointset", joints))
            .kid(set("ForceSet", "forceset", forces)),
    );
    xml::document(&root)
}

#[cfg(test)]
mod tests {
    use super::*;
    use quick_xml::events::Event;
    use quick_xml::Reader;

    /// Every element of `text` as (tag, name attribute, text), checking that it parses.
    fn elements(text: &str) -> Vec<(String, Option<String>, String)> {
        let mut r = Reader::from_str(text);
        let mut out: Vec<(String, Option<String>, String)> = Vec::new();
        let mut open: Vec<usize> = Vec::new();
        loop {
            match r.read_event().expect("the document parses") {
                ev @ (Event::Start(_) | Event::Empty(_)) => {
                    let (Event::Start(e) | Event::Empty(e)) = &ev else {
                        unreachable!()
                    };
                    let name = e
                        .attributes()
                        .flatten()
                        .find(|a| a.key.as_ref() == "name")
                        .map(|a| a.value.to_string());
                    out.push((e.name().as_ref().to_string(), name, String::new()));
                    if matches!(ev, Event::Start(_)) {
                        open.push(out.len() - 1);
                    }
                }
                Event::Text(t) => {
                    if let Some(&k) = open.last() {
                        out[k].2.push_str(&t.into_inner());
                    }
                }
                Event::End(_) => {
                    open.pop();
                }
                Event::Eof => break,
                _ => {}
            }
        }
        out
    }

    fn count(els: &[(String, Option<String>, String)], tag: &str) -> usize {
        els.iter().filter(|e| e.0 == tag).count()
    }

    fn table2() -> (Case, Model, Design, Device) {
        let case = Case::default();
        let model = case.model().unwrap();
        let design = Design::table2();
        let device = model.build_device(&design, 0.0).unwrap();
        (case, model, design, device)
    }

    #[test]
    fn the_standalone_model_parses_back_with_the_systems_parts() {
        let (case, model, design, device) = table2();
        let text = standalone(&case, &model, &design, &device, 2);
        assert!(text.contains("<OpenSimDocument Version=\"40000\">"));
        assert!(!text.contains("NaN") && !text.contains("inf"));
        let els = elements(&text);
        // Pelvis, six point masses, two legs of thigh, shank and foot.
        assert_eq!(count(&els, "Body"), 1 + 6 + 6);
        assert_eq!(count(&els, "WeldJoint"), 6 + 2);
        assert_eq!(count(&els, "CustomJoint"), 1 + 2 * 2);
        // Rods 2 and 4 have L0 < 0 (pulley springs, docs/MODEL.md §8): an expression force each.
        assert_eq!(count(&els, "ExpressionBasedPointToPointForce"), 2);
        assert_eq!(count(&els, "PointToPointSpring"), 4);
        assert!(device.rods[1].l0 < 0.0 && device.rods[3].l0 < 0.0);
        assert_eq!(count(&els, "PrescribedForce"), 2); // support, upper-body weight
                                                       // Six free or prescribed pelvis coordinates and three per leg; the splines of the
                                                       // prescribed ones have 2·200 + 1 samples each.
        assert_eq!(count(&els, "Coordinate"), 6 + 2 * 3);
        let splines: Vec<_> = els.iter().filter(|e| e.0 == "SimmSpline").collect();
        assert_eq!(splines.len(), 3 + 2 * 3);
        let xs = els.iter().find(|e| e.0 == "x").unwrap();
        assert_eq!(xs.2.split_whitespace().count(), 2 * SAMPLES_PER_CYCLE + 1);
        // Rest lengths are the device's L0, read back exactly.
        let rest: Vec<f64> = els
            .iter()
            .filter(|e| e.0 == "rest_length")
            .map(|e| e.2.parse().unwrap())
            .collect();
        let expected: Vec<f64> = device
            .rods
            .iter()
            .map(|r| r.l0)
            .filter(|l| *l >= 0.0)
            .collect();
        assert_eq!(rest, expected);
        // Every name is unique.
        let mut names: Vec<_> = els
            .iter()
            .filter(|e| ["Body", "WeldJoint", "CustomJoint", "Coordinate"].contains(&e.0.as_str()))
            .filter_map(|e| e.1.clone())
            .collect();
        let n = names.len();
        names.sort();
        names.dedup();
        assert_eq!(names.len(), n);
        // Gravity along −Y (up in OpenSim ground).
        let g = els.iter().find(|e| e.0 == "gravity").unwrap();
        assert_eq!(g.2, "0 -9.81 0");
    }

    #[test]
    fn c_sends_the_models_axes_to_opensims() {
        assert_eq!(to_opensim(&Vector3::x()), [0.0, 0.0, 1.0]); // right → Z
        assert_eq!(to_opensim(&Vector3::y()), [1.0, 0.0, 0.0]); // forward → X
        assert_eq!(to_opensim(&Vector3::z()), [0.0, 1.0, 0.0]); // up → Y
    }

    #[test]
    fn a_damped_rod_is_an_expression_of_its_stiffness_rest_length_and_damping() {
        let e = spring(
            "s",
            ("ground", "/ground"),
            [0.0; 3],
            ("pelvis", "/bodyset/pelvis"),
            [1.0, 0.0, 0.0],
            120.5,
            0.25,
            7.0,
        );
        assert_eq!(e.name, "ExpressionBasedPointToPointForce");
        let expr = e.kids.iter().find(|k| k.name == "expression").unwrap();
        assert_eq!(expr.text.as_deref(), Some("120.5*(d-(0.25))+7*ddot"));
        let plain = spring(
            "s",
            ("ground", "/ground"),
            [0.0; 3],
            ("pelvis", "/bodyset/pelvis"),
            [1.0, 0.0, 0.0],
            120.5,
            0.25,
            0.0,
        );
        assert_eq!(plain.name, "PointToPointSpring");
    }

    const MINI: &str = r#"<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000">
	<Model name="mini">
		<BodySet name="bodyset">
			<objects>
				<Body name="pelvis">
					<mass>10</mass>
				</Body>
			</objects>
		</BodySet>
		<JointSet name="jointset">
			<objects />
		</JointSet>
		<ForceSet name="forceset">
			<objects>
			</objects>
		</ForceSet>
	</Model>
</OpenSimDocument>
"#;

    fn trial_case() -> Case {
        let mut case = Case::default();
        let mut reference = pelvic_core::model::gait::embedded_coefficients()
            .unwrap()
            .clone();
        let src = pelvic_core::model::gait::TrialSource {
            file: "trial.mot".into(),
            events: "given".into(),
            strides_s: vec![[0.0, 1.44]],
            stride_time_s: 1.44,
            speed_m_s: 0.6,
            symmetric: true,
            com: "measured".into(),
            residual_rms: Default::default(),
            residual_harmonics: 8,
            angles_mean_rad: Default::default(),
            angles_sd_rad: Default::default(),
            zero_posture: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
            mean_pelvis_position_m: [0.0, 0.95, 0.0],
            measured_grf: None,
        };
        reference.source = Some(src);
        case.reference = Some(reference);
        case
    }

    #[test]
    fn into_adds_the_device_and_changes_nothing_else() {
        let case = trial_case();
        let model = case.model().unwrap();
        let design = Design::table2();
        let device = model.build_device(&design, 0.0).unwrap();
        let out = into_model(MINI, &case, &model, &design, &device, false).unwrap();
        let els = elements(&out);
        assert_eq!(count(&els, "Body"), 1 + 6);
        assert_eq!(count(&els, "WeldJoint"), 6);
        assert_eq!(count(&els, "PrescribedForce"), 1);
        assert_eq!(
            count(&els, "PointToPointSpring") + count(&els, "ExpressionBasedPointToPointForce"),
            6
        );
        // The original text is still there, line by line, in order.
        let kept: Vec<&str> = MINI
            .lines()
            .filter(|l| !l.contains("<objects />"))
            .collect();
        let mut it = out.lines();
        for line in kept {
            assert!(it.any(|l| l == line), "missing or reordered: {line}");
        }
        // Twice is refused: the names are taken.
        let again = into_model(&out, &case, &model, &design, &device, false);
        assert!(matches!(again, Err(OsimError::NameTaken(n)) if n == "device_rod1_mass"));
        let no_pelvis = MINI.replace("\"pelvis\"", "\"hips\"");
        assert!(matches!(
            into_model(&no_pelvis, &case, &model, &design, &device, false),
            Err(OsimError::NoPelvis)
        ));
        // Without a trial's zero posture it cannot place the device.
        let plain = Case::default();
        assert!(matches!(
            into_model(MINI, &plain, &model, &design, &device, false),
            Err(OsimError::NoZeroPosture)
        ));
        assert!(matches!(
            into_model("<a><b></a>", &case, &model, &design, &device, false),
            Err(OsimError::Xml(_))
        ));
    }
}
