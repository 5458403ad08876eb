//! The device added to a user's gait2354/2392-style OpenSim model: the rods' point masses
//! welded to the model's `pelvis` body, the springs (and dampers) from anchors on ground, the
//! body-weight support at G. Nothing else of the model changes: its text is copied event by
//! event and the device's components are inserted at the end of its `BodySet`, `JointSet`
//! and `ForceSet`.
//!
//! Where the device sits: a vector v of the model's pelvis frame P is, in the OpenSim pelvis
//! body, Cᵀ·R̄ᵀ·v (R_os = Cᵀ·R·R̄·C, `trial::convention`), measured from G, which is the
//! gait2392 COM offset (−0.0707, 0, 0) m (scaled with the height) from the pelvis origin. The
//! model's N origin (the mean COM) is the trial's mean pelvis position in OpenSim ground, as
//! `simulate --out-mot` writes it, so an anchor A (N) is at that point + Cᵀ·A. The anchors are
//! on ground: N is the treadmill frame (docs/OPENSIM.md says why). For an over-ground trial
//! (`--overground`) they are on `device_frame`, a body on a slider along ground X whose
//! coordinate is prescribed as v·(t − t̄): N's origin moving at the walking speed, at the mean
//! pelvis position at t̄, the time the trial's mean position refers to.

use std::collections::BTreeSet;

use nalgebra::Vector3;
use quick_xml::events::{BytesText, Event};
use quick_xml::{Reader, Writer};

use pelvic_core::case::Case;
use pelvic_core::model::dynamics::Device;
use pelvic_core::model::subject::REFERENCE_HEIGHT_M;
use pelvic_core::model::{Design, Model};
use pelvic_core::trial::convention::ground_to_model;
use pelvic_core::trial::reference::PELVIS_COM_OFFSET_M;

use super::{body, constant_force, rod_components, rod_names, El, OsimError, SUPPORT};

/// The sets the device is added to.
const SETS: [&str; 3] = ["BodySet", "JointSet", "ForceSet"];

/// The device's components for the user's model: bodies, joints, forces.
fn components(
    case: &Case,
    model: &Model,
    design: &Design,
    device: &Device,
    overground: bool,
) -> Result<[Vec<El>; 3], OsimError> {
    let src = case
        .reference
        .as_ref()
        .and_then(|r| r.source.as_ref())
        .ok_or(OsimError::NoZeroPosture)?;
    let r_bar = nalgebra::Matrix3::from_fn(|i, j| src.zero_posture[i][j]);
    let ct = ground_to_model().transpose();
    let sh = model.subject.height_m / REFERENCE_HEIGHT_M;
    let g_in_pelvis = Vector3::from(PELVIS_COM_OFFSET_M) * sh;
    let on_pelvis = |v_p: &Vector3<f64>| -> [f64; 3] {
        let w = g_in_pelvis + ct * r_bar.transpose() * v_p;
        [w.x, w.y, w.z]
    };
    let base = Vector3::from(src.mean_pelvis_position_m);
    let pelvis = "/bodyset/pelvis";
    let (mut bodies, mut joints, mut forces) = (Vec::new(), Vec::new(), Vec::new());
    // Where the anchors are: ground, or the moving frame (its origin is N's origin).
    let (anchor_body, anchor_origin) = if overground {
        let v = case.belt_speed_m_s;
        let t_ref = src
            .strides_s
            .iter()
            .map(|[t0, t1]| t0 + REFERENCE_PHASE_MEAN * (t1 - t0))
            .sum::<f64>()
            / src.strides_s.len().max(1) as f64;
        bodies.push(body(FRAME, FRAME_MASS_KG, [0.0; 3], FRAME_INERTIA));
        joints.push(slider(&base, v, t_ref));
        ((FRAME, FRAME_PATH), Vector3::zeros())
    } else {
        (("ground", "/ground"), base)
    };
    let [rod_bodies, rod_joints, rod_forces] = rod_components(
        design,
        device,
        pelvis,
        anchor_body,
        on_pelvis,
        |a_n: &Vector3<f64>| {
            let a = anchor_origin + ct * a_n;
            [a.x, a.y, a.z]
        },
    );
    bodies.extend(rod_bodies);
    joints.extend(rod_joints);
    forces.extend(rod_forces);
    forces.push(constant_force(
        SUPPORT,
        pelvis,
        [0.0, device.f_g_n, 0.0],
        [g_in_pelvis.x, g_in_pelvis.y, g_in_pelvis.z],
    ));
    Ok([bodies, joints, forces])
}

/// The moving frame of an over-ground trial: body, joint and coordinate names.
pub const FRAME: &str = "device_frame";
const FRAME_PATH: &str = "/bodyset/device_frame";
const FRAME_JOINT: &str = "device_frame_slider";
/// The slider's coordinate (m): N's origin ahead of the trial's mean pelvis position.
pub const FRAME_COORDINATE: &str = "device_frame_tx";
/// The frame's mass (kg): driven by its prescribed slider, it moves nothing else; not zero,
/// since Simbody's forward dynamics gives NaN with a massless body.
const FRAME_MASS_KG: f64 = 1.0;
const FRAME_INERTIA: &str = "0.01 0.01 0.01 0 0 0";
/// The mean phase of the 100 resampled phases i/100 of a stride (0.495): the trial's mean
/// pelvis position is its position at this phase of each stride when it travels uniformly.
const REFERENCE_PHASE_MEAN: f64 = 0.495;

/// The slider of the moving frame: along ground X from `origin` (m, OpenSim ground), its
/// coordinate prescribed as `speed`·(t − `t_ref`) (m/s, s).
fn slider(origin: &Vector3<f64>, speed: f64, t_ref: f64) -> El {
    let coordinate = El::named("Coordinate", FRAME_COORDINATE)
        .kid(El::text("default_value", super::xml::num(-speed * t_ref)))
        .kid(El::text("default_speed_value", super::xml::num(speed)))
        .kid(El::text("range", "-1000 1000"))
        .kid(El::text("clamped", "false"))
        .kid(El::text("locked", "false"))
        .kid(
            El::new("prescribed_function").kid(El::named("LinearFunction", "walking").kid(
                El::text(
                    "coefficients",
                    format!(
                        "{} {}",
                        super::xml::num(speed),
                        super::xml::num(-speed * t_ref)
                    ),
                ),
            )),
        )
        .kid(El::text("prescribed", "true"));
    let frames = El::new("frames")
        .kid(
            El::named("PhysicalOffsetFrame", "parent_offset")
                .kid(El::text("socket_parent", "/ground"))
                .kid(El::text(
                    "translation",
                    super::xml::vec3([origin.x, origin.y, origin.z]),
                ))
                .kid(El::text("orientation", "0 0 0")),
        )
        .kid(
            El::named("PhysicalOffsetFrame", "child_offset")
                .kid(El::text("socket_parent", FRAME_PATH))
                .kid(El::text("translation", "0 0 0"))
                .kid(El::text("orientation", "0 0 0")),
        );
    El::named("SliderJoint", FRAME_JOINT)
        .kid(El::text("socket_parent_frame", "parent_offset"))
        .kid(El::text("socket_child_frame", "child_offset"))
        .kid(El::new("coordinates").kid(coordinate))
        .kid(frames)
}

/// The names the device takes in a model of `rods` rods.
pub fn device_names(rods: usize) -> Vec<String> {
    let mut v: Vec<String> = (1..=rods).flat_map(rod_names).collect();
    v.push(SUPPORT.into());
    v.extend([FRAME, FRAME_JOINT, FRAME_COORDINATE].map(String::from));
    v
}

fn xml_err(e: impl std::fmt::Display) -> OsimError {
    OsimError::Xml(e.to_string())
}

/// The `name` attribute of an element, if any.
fn name_of(e: &quick_xml::events::BytesStart) -> Option<String> {
    e.attributes()
        .flatten()
        .find(|a| a.key.as_ref() == "name")
        .map(|a| a.value.to_string())
}

/// What the first pass finds: every `name`, whether `pelvis` is a body, which sets have
/// `<objects>`.
struct Survey {
    names: BTreeSet<String>,
    pelvis: bool,
    sets: [bool; 3],
}

fn survey(text: &str) -> Result<Survey, OsimError> {
    let mut r = Reader::from_str(text);
    let mut stack: Vec<String> = Vec::new();
    let mut s = Survey {
        names: BTreeSet::new(),
        pelvis: false,
        sets: [false; 3],
    };
    loop {
        let ev = r.read_event().map_err(xml_err)?;
        match &ev {
            Event::Start(e) | Event::Empty(e) => {
                let tag = e.name().as_ref().to_string();
                let name = name_of(e);
                if let Some(n) = &name {
                    s.names.insert(n.clone());
                }
                let parent = stack.iter().rev().take(2).cloned().collect::<Vec<_>>();
                if tag == "Body"
                    && name.as_deref() == Some("pelvis")
                    && parent.first().map(String::as_str) == Some("objects")
                    && parent.get(1).map(String::as_str) == Some("BodySet")
                {
                    s.pelvis = true;
                }
                if tag == "objects" {
                    if let Some(k) = stack.last().and_then(|p| SETS.iter().position(|x| x == p)) {
                        s.sets[k] = true;
                    }
                }
                if matches!(ev, Event::Start(_)) {
                    stack.push(tag);
                }
            }
            Event::End(_) => {
                stack.pop();
            }
            Event::Eof => break,
            _ => {}
        }
    }
    Ok(s)
}

/// Indented text of `els` at `depth` tabs, for insertion as raw XML.
fn fragment(els: &[El], depth: usize) -> String {
    let mut out = String::new();
    for e in els {
        let mut w = Writer::new_with_indent(Vec::new(), b'\t', 1);
        let _ = e.write(&mut w);
        let text = String::from_utf8(w.into_inner()).unwrap_or_default();
        let pad = "\t".repeat(depth);
        for line in text.lines() {
            out.push('\n');
            out.push_str(&pad);
            out.push_str(line);
        }
    }
    out
}

/// The user's model `text` with the device added (see the module's documentation); the
/// anchors on a frame moving at the walking speed when `overground`.
pub fn into_model(
    text: &str,
    case: &Case,
    model: &Model,
    design: &Design,
    device: &Device,
    overground: bool,
) -> Result<String, OsimError> {
    let found = survey(text)?;
    if !found.pelvis {
        return Err(OsimError::NoPelvis);
    }
    for (k, set) in SETS.iter().enumerate() {
        if !found.sets[k] {
            return Err(OsimError::NoSet(set));
        }
    }
    if let Some(n) = device_names(design.rods.len())
        .into_iter()
        .find(|n| found.names.contains(n))
    {
        return Err(OsimError::NameTaken(n));
    }
    let parts = components(case, model, design, device, overground)?;
    let mut r = Reader::from_str(text);
    let mut w = Writer::new(Vec::new());
    let mut stack: Vec<String> = Vec::new();
    let set_of = |stack: &[String]| stack.last().and_then(|p| SETS.iter().position(|x| x == p));
    loop {
        let ev = r.read_event().map_err(xml_err)?;
        match ev {
            Event::Eof => break,
            Event::Start(e) => {
                stack.push(e.name().as_ref().to_string());
                w.write_event(Event::Start(e)).map_err(xml_err)?;
            }
            Event::End(e) => {
                let tag = stack.pop().unwrap_or_default();
                if tag == "objects" {
                    if let Some(k) = set_of(&stack) {
                        let depth = stack.len() + 1;
                        let raw = fragment(&parts[k], depth) + "\n" + &"\t".repeat(depth - 1);
                        w.write_event(Event::Text(BytesText::from_escaped(raw)))
                            .map_err(xml_err)?;
                    }
                }
                w.write_event(Event::End(e)).map_err(xml_err)?;
            }
            Event::Empty(e) if e.name().as_ref() == "objects" && set_of(&stack).is_some() => {
                let k = set_of(&stack).unwrap_or(0);
                let depth = stack.len() + 1;
                let raw = fragment(&parts[k], depth) + "\n" + &"\t".repeat(depth - 1);
                let start = e.to_owned();
                let end = start.to_end().into_owned();
                w.write_event(Event::Start(start)).map_err(xml_err)?;
                w.write_event(Event::Text(BytesText::from_escaped(raw)))
                    .map_err(xml_err)?;
                w.write_event(Event::End(end)).map_err(xml_err)?;
            }
            other => w.write_event(other).map_err(xml_err)?,
        }
    }
    String::from_utf8(w.into_inner()).map_err(xml_err)
}
