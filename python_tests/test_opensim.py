"""The device in OpenSim (docs/OPENSIM.md), checked by OpenSim's own engine (the `opensim`
wheel, Simbody underneath), an implementation independent of the project's:

* loading: `osim` and `osim --into` outputs load, initSystem() succeeds, no warning beyond the
  user's model's missing-geometry notes;
* forces: along a 10-cycle `simulate` run of the Table 2 design and of a damped stable optimum
  of the b5a582c study snapshot (crates/core/tests/data/study-b5a582c), OpenSim's spring lengths, tensions and rates and the device's net force and
  moment about G equal the CSV's (1e-9 relative);
* inverse dynamics: OpenSim's InverseDynamicsSolver on the stand-alone model with q, q̇, q̈
  from the CSV gives the generalized forces of the stance hip's loads, τ_h + (R ρ_H) × F_h about
  G and F_h (1e-6 relative, one whole cycle, both designs, ability 0 and 0.6);
* into a user's model: the device added to gait2354 loads, and at the poses of the trial's
  exported motion its spring lengths and tensions equal the project's (1e-6).

The prescribed motion (COM, legs) is evaluated here from the committed Fourier coefficients
(data/gait_reference.json), not read from the project's output.
"""

import json
import math
import subprocess
from pathlib import Path

import numpy as np
import pytest

import opensim as osim

ROOT = Path(__file__).resolve().parent.parent
GAIT2354 = ROOT / "data" / "opensim" / "gait2354_simbody.osim"
TRIAL_IK = ROOT / "data" / "raw" / "opensim" / "subject01_walk1_ik.mot"
TRIAL_GRF = ROOT / "data" / "raw" / "opensim" / "subject01_walk1_grf.mot"
STRIDE = 1.44  # s, the default stride time
HARMONICS = 8
HIP = np.array([0.0835, 0.0, -0.0661])  # right hip centre in P (m), docs/MODEL.md §2
DAMPED = ROOT / "crates" / "core" / "tests" / "data" / "study-b5a582c" / "ability0_free_stable_dampers.design.json"
# C: OpenSim ground (X forward, Y up, Z right) -> N (X right, Y forward, Z up).
C = np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])

osim.Logger.setLevelString("warn")


def run(cli, *args):
    out = subprocess.run([cli, *map(str, args)], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    return out.stdout


def read_csv(path):
    with open(path) as f:
        head = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {h: data[:, i] for i, h in enumerate(head)}


def rotation(q):
    """R = Rz(ψ)·Ry(θ)·Rx(φ)."""
    ps, th, ph = q
    rz = np.array([[math.cos(ps), -math.sin(ps), 0], [math.sin(ps), math.cos(ps), 0], [0, 0, 1]])
    ry = np.array([[math.cos(th), 0, math.sin(th)], [0, 1, 0], [-math.sin(th), 0, math.cos(th)]])
    rx = np.array([[1, 0, 0], [0, math.cos(ph), -math.sin(ph)], [0, math.sin(ph), math.cos(ph)]])
    return rz @ ry @ rx


def e_matrix(q):
    """ω (N) = E(q)·q̇ (docs/MODEL.md §1)."""
    ps, th, _ = q
    return np.array([
        [0.0, -math.sin(ps), math.cos(ps) * math.cos(th)],
        [0.0, math.cos(ps), math.sin(ps) * math.cos(th)],
        [1.0, 0.0, -math.sin(th)],
    ])


class Series:
    """The Fourier series of a gait reference (the committed file, or a trial's `gait --out`
    reference), evaluated with derivatives."""

    def __init__(self, signals=None, stride=STRIDE, n=HARMONICS):
        if signals is None:
            signals = json.load(open(ROOT / "data" / "gait_reference.json"))["signals"]
        self.s = {k: (v["series"]["a0"], np.array(v["series"]["a"][:n]), np.array(v["series"]["b"][:n]))
                  for k, v in signals.items()}
        self.T = stride

    def pva(self, name, t, shift=0.0):
        a0, a, b = self.s[name]
        w = 2 * math.pi * np.arange(1, len(a) + 1) / self.T
        x = w * (t + shift * self.T)
        c, s = np.cos(x), np.sin(x)
        return (a0 + a @ c + b @ s, w @ (-a * s + b * c), -(w * w) @ (a * c + b * s))

    def leg(self, name, left, t):
        """A right-leg signal, or the left leg's: its own series when the reference has one
        (a trial used as measured), else the right's half a cycle later."""
        if not left:
            return self.pva(name, t)
        if "left_" + name in self.s:
            return self.pva("left_" + name, t)
        return self.pva(name, t, 0.5)


def leg_coordinates(series, t):
    """{coordinate: (q, q̇, q̈)} of both legs and G's translation at t."""
    out = {}
    for suffix, left in (("r", False), ("l", True)):
        f = series.leg("hip_flexion_rad", left, t)
        g = series.leg("hip_adduction_rad", left, t)
        k = series.leg("knee_flexion_rad", left, t)
        out[f"hip_flexion_{suffix}"] = f
        out[f"hip_adduction_{suffix}"] = g
        out[f"knee_angle_{suffix}"] = tuple(-x for x in k)
    # tx forward = N Y, ty up = N Z, tz right = N X.
    out["pelvis_tx"] = series.pva("com_y_m", t)
    out["pelvis_ty"] = series.pva("com_z_m", t)
    out["pelvis_tz"] = series.pva("com_x_m", t)
    return out


def load(path, massless=None):
    """An OpenSim model and its initial state; `massless` names bodies whose mass is removed."""
    m = osim.Model(str(path))
    for name in massless or ():
        b = m.updBodySet().get(name)
        b.setMass(0.0)
        b.setInertia(osim.Inertia(0.0, 0.0, 0.0))
    return m, m.initSystem()


def u_index(m, s):
    """Each coordinate's index in the state's u (found by setting distinct speeds)."""
    cs = m.getCoordinateSet()
    names = [cs.get(i).getName() for i in range(cs.getSize())]
    for i, n in enumerate(names):
        cs.get(n).setSpeedValue(s, float(i + 1))
    u = s.getU()
    return {names[int(round(u.get(j))) - 1]: j for j in range(u.size())}


def set_state(m, s, values):
    """Set coordinates (value, speed) without assembly, then realize velocities."""
    cs = m.getCoordinateSet()
    for name, (q, u) in values.items():
        c = cs.get(name)
        c.setValue(s, q, False)
        c.setSpeedValue(s, u)
    m.realizeVelocity(s)


@pytest.fixture(scope="session")
def work(tmp_path_factory, cli_path):
    """The runs and models of the checks, built once: one simulate per design and ability;
    besides the two designs, Table 2 on the example trial's gait and with the upper body's
    inertial force."""
    d = tmp_path_factory.mktemp("opensim")
    for key, design in (("table2", "table2"), ("damped", DAMPED)):
        run(cli_path, "osim", "--design", design, "--cycles", 10, "--out", d / f"{key}.osim")
        run(cli_path, "simulate", "--design", design, "--cycles", 10, "--out", d / f"{key}_a0.csv")
        run(cli_path, "simulate", "--design", design, "--ability", 0.6, "--cycles", 1,
            "--out", d / f"{key}_a60.csv")
    run(cli_path, "gait", TRIAL_IK, "--grf", TRIAL_GRF, "--out", d / "gait.json")
    trial = ("--gait", TRIAL_IK, "--grf", TRIAL_GRF)
    for key, osim_opts, sim_opts in (("trial", ("--gait", d / "gait.json"), trial),
                                     ("inertia", ("--upper-body-inertia",), ("--upper-body-inertia",))):
        run(cli_path, "osim", "--design", "table2", "--cycles", 1, *osim_opts, "--out", d / f"{key}.osim")
        for ability, name in ((0.0, "a0"), (0.6, "a60")):
            run(cli_path, "simulate", "--design", "table2", "--ability", ability, *sim_opts,
                "--out", d / f"{key}_{name}.csv")
    return d


def series_of(work, key):
    """The gait reference a run of `key` used."""
    if key != "trial":
        return Series()
    g = json.load(open(work / "gait.json"))
    return Series(g["reference"]["signals"], g["stride_time_s"])


def warnings_of(path, model_file):
    """Warnings OpenSim logs while loading `model_file` and initialising it."""
    log = path / f"{Path(model_file).stem}.log"
    osim.Logger.removeFileSink()
    osim.Logger.addFileSink(str(log))
    osim.Logger.setLevelString("info")
    m = osim.Model(str(model_file))
    m.initSystem()
    osim.Logger.setLevelString("warn")
    osim.Logger.removeFileSink()
    return [l for l in log.read_text().splitlines() if "[warning]" in l or "[error]" in l]


def test_the_standalone_model_loads_without_warnings(work):
    for key in ("table2", "damped", "trial", "inertia"):
        p = work / f"{key}.osim"
        assert '<OpenSimDocument Version="40000">' in p.read_text()
        assert warnings_of(work, p) == []
        m, s = load(p)
        upper = 1 if key == "inertia" else 0  # the upper body as a point mass at G
        assert m.getNumBodies() == 1 + 6 + 6 + upper  # pelvis, six point masses, two legs of three
        names = {m.getForceSet().get(i).getName() for i in range(m.getForceSet().getSize())}
        assert {f"device_rod{i}_spring" for i in range(1, 7)} | {"device_support"} <= names
        assert ("upper_body_weight" in names) == (key != "inertia")
        assert m.getNumCoordinates() == 6 + 2 * 3


def device_in_opensim(m, s, damping):
    """Per spring (length, spring tension, rate) and the net force and moment about G (N)."""
    pelvis = m.getBodySet().get("pelvis")
    g_os = np.array(pelvis.getPositionInGround(s).to_numpy())
    fs = m.getForceSet()
    springs, force, moment = [], np.zeros(3), np.zeros(3)
    m.realizeDynamics(s)
    for i, c in enumerate(damping, start=1):
        f = fs.get(f"device_rod{i}_spring")
        v = f.getRecordValues(s)
        rec = np.array([v.get(j) for j in range(v.size())])
        a, f_p, p = rec[3:6], rec[6:9], rec[9:12]  # ground point, force on pelvis, pelvis point
        ell = a - p
        length = np.linalg.norm(ell)
        p_local = m.getGround().findStationLocationInAnotherFrame(s, osim.Vec3(*p), pelvis)
        v_p = np.array(pelvis.findStationVelocityInGround(s, p_local).to_numpy())
        rate = -ell @ v_p / length
        total = f_p @ ell / length
        springs.append((length, total - c * rate, rate))
        force += f_p
        moment += np.cross(p - g_os, f_p)
    return springs, C @ force, C @ moment


def damping_of(key):
    """The damper coefficients (N·s/m) of a run's design, from its file."""
    if key != "damped":
        return [0.0] * 6
    rods = json.load(open(DAMPED))
    rods = rods.get("design", rods)["rods"]
    return [r.get("c_n_s_per_m", 0.0) for r in rods]


@pytest.mark.parametrize("key", ["table2", "damped"])
def test_opensim_springs_and_device_load_equal_the_csv(work, key):
    csv = read_csv(work / f"{key}_a0.csv")
    m, s = load(work / f"{key}.osim")
    series = Series()
    c = damping_of(key)
    assert key == "table2" or max(c) > 0.0, "the damped optimum has dampers"
    rows = np.linspace(0, len(csv["time"]) - 1, 67).astype(int)  # ≥ 50 instants over 10 cycles
    worst = {"length": 0.0, "tension": 0.0, "rate": 0.0, "force": 0.0, "moment": 0.0}
    for r in rows:
        t = csv["time"][r]
        vals = {n: (q, u) for n, (q, u, _) in leg_coordinates(series, t).items()}
        for a in ("psi", "theta", "phi"):
            vals[f"pelvis_{a}"] = (csv[f"pelvis.{a}"][r], csv[f"pelvis.{a}_dot"][r])
        s.setTime(t)
        set_state(m, s, vals)
        springs, force, moment = device_in_opensim(m, s, c)
        for i, (length, tension, rate) in enumerate(springs, start=1):
            scale_l = np.max(np.abs(csv[f"device.rod[{i}].length"]))
            scale_t = max(np.max(np.abs(csv[f"device.rod[{i}].tension"])), 1e-12)
            scale_r = np.max(np.abs(csv[f"device.rod[{i}].rate"]))
            worst["length"] = max(worst["length"], abs(length - csv[f"device.rod[{i}].length"][r]) / scale_l)
            worst["tension"] = max(worst["tension"], abs(tension - csv[f"device.rod[{i}].tension"][r]) / scale_t)
            worst["rate"] = max(worst["rate"], abs(rate - csv[f"device.rod[{i}].rate"][r]) / scale_r)
        for name, v in (("force", force), ("moment", moment)):
            ref = np.array([csv[f"device.{name}_{x}"][r] for x in "xyz"])
            scale = max(np.max(np.abs(np.array([csv[f"device.{name}_{x}"] for x in "xyz"]))), 1e-12)
            worst[name] = max(worst[name], np.max(np.abs(v - ref)) / scale)
    print(f"{key}: worst relative differences {worst}")
    assert all(v <= 1e-9 for v in worst.values()), worst


@pytest.mark.parametrize("key", ["table2", "damped", "trial", "inertia"])
@pytest.mark.parametrize("ability", ["a0", "a60"])
def test_opensim_inverse_dynamics_gives_the_stance_hip_loads(work, key, ability):
    """OpenSim's ID on the stand-alone model (the stance leg's masses removed: in the model the
    stance leg acts on S only through F_h and τ_h at H, docs/MODEL.md §5) with q, q̇, q̈ from the CSV:
    the rotational generalized forces are Eᵀ·(τ_h + (R ρ_H) × F_h), the translational ones F_h."""
    csv = read_csv(work / f"{key}_{ability}.csv")
    series = series_of(work, key)
    steps = int(round(series.T / (csv["time"][1] - csv["time"][0])))
    assert len(csv["time"]) > steps
    models = {}
    for side, leg in ((1, "r"), (2, "l")):
        m, s = load(work / f"{key}.osim", massless=[f"thigh_{leg}", f"shank_{leg}", f"foot_{leg}"])
        models[side] = (m, s, u_index(m, s), osim.InverseDynamicsSolver(m))
    got, want = [], []
    for r in range(steps):  # one whole cycle (the last row is the next cycle's start)
        t = csv["time"][r]
        side = int(csv["stance.side"][r])
        m, s, idx, solver = models[side]
        pres = leg_coordinates(series, t)
        vals = {n: (q, u) for n, (q, u, _) in pres.items()}
        acc = {n: a for n, (_, _, a) in pres.items()}
        q = np.array([csv[f"pelvis.{a}"][r] for a in ("psi", "theta", "phi")])
        for a in ("psi", "theta", "phi"):
            vals[f"pelvis_{a}"] = (csv[f"pelvis.{a}"][r], csv[f"pelvis.{a}_dot"][r])
            acc[f"pelvis_{a}"] = csv[f"pelvis.{a}_ddot"][r]
        s.setTime(t)
        set_state(m, s, vals)
        udot = osim.Vector(s.getNU(), 0.0)
        for n, j in idx.items():
            udot.set(j, acc[n])
        res = solver.solve(s, udot)
        res = np.array([res.get(j) for j in range(res.size())])
        tau = np.array([csv[f"hip.torque_patient_{x}"][r] for x in "xyz"])
        f_h = np.array([csv[f"hip.force_{x}"][r] for x in "xyz"])
        rho_h = HIP * np.array([1.0 if side == 1 else -1.0, 1.0, 1.0])
        moment = tau + np.cross(rotation(q) @ rho_h, f_h)
        expect_rot = e_matrix(q).T @ moment
        expect_tr = C.T @ f_h  # tx, ty, tz = forward, up, right
        got.append(np.concatenate([res[[idx[f"pelvis_{a}"] for a in ("psi", "theta", "phi")]],
                                   res[[idx[f"pelvis_t{a}"] for a in "xyz"]]]))
        want.append(np.concatenate([expect_rot, expect_tr]))
    got, want = np.array(got), np.array(want)
    worst_rot = np.max(np.abs(got[:, :3] - want[:, :3])) / np.max(np.abs(want[:, :3]))
    worst_tr = np.max(np.abs(got[:, 3:] - want[:, 3:])) / np.max(np.abs(want[:, 3:]))
    print(f"{key} {ability}: ID relative differences: rotations {worst_rot:.3e}, translations {worst_tr:.3e}")
    assert worst_rot <= 1e-6 and worst_tr <= 1e-6, (worst_rot, worst_tr)


def read_mot(path):
    lines = Path(path).read_text().splitlines()
    end = next(i for i, l in enumerate(lines) if l.strip() == "endheader")
    head = lines[end + 1].split("\t")
    data = np.array([[float(x) for x in l.split("\t")] for l in lines[end + 2:] if l.strip()])
    return {h: data[:, i] for i, h in enumerate(head)}, lines[:end]


@pytest.fixture(scope="session")
def patient(tmp_path_factory, cli_path):
    """gait2354 with the Table 2 device for the example trial, and the project's own run of
    that trial (CSV and the exported motion)."""
    d = tmp_path_factory.mktemp("patient")
    run(cli_path, "gait", TRIAL_IK, "--grf", TRIAL_GRF, "--out", d / "gait.json")
    run(cli_path, "osim", "--design", "table2", "--into", GAIT2354, "--gait", d / "gait.json",
        "--out", d / "patient.osim")
    run(cli_path, "simulate", "--design", "table2", "--gait", TRIAL_IK, "--grf", TRIAL_GRF,
        "--out", d / "run.csv", "--out-mot", d / "run.mot")
    # The trial itself instead of its gait JSON gives the same model.
    run(cli_path, "osim", "--design", "table2", "--into", GAIT2354, "--gait", TRIAL_IK,
        "--grf", TRIAL_GRF, "--out", d / "patient_from_trial.osim")
    assert (d / "patient_from_trial.osim").read_bytes() == (d / "patient.osim").read_bytes()
    run(cli_path, "osim", "--design", "table2", "--into", GAIT2354, "--gait", d / "gait.json",
        "--overground", "--out", d / "patient_overground.osim")
    return d


@pytest.mark.parametrize("name", ["patient.osim", "patient_overground.osim"])
def test_the_patient_model_loads_with_only_missing_geometry_notes(patient, name):
    warnings = warnings_of(patient, patient / name)
    assert warnings, "gait2354 names display meshes that are not shipped: OpenSim notes them"
    assert all("Couldn't find file" in w and ".vtp" in w for w in warnings), warnings
    text = (patient / name).read_text()
    original = GAIT2354.read_text()
    frame = 1 if "overground" in name else 0  # the anchors' moving frame and its slider
    assert text.count("<Body name=") == original.count("<Body name=") + 6 + frame
    # Nothing else changes: every line of the model is still there, in order.
    lines = iter(text.splitlines())
    for line in original.splitlines():
        assert any(l == line for l in lines), f"changed or reordered: {line!r}"
    m, _ = load(patient / name)
    assert m.getNumCoordinates() == osim.Model(str(GAIT2354)).getNumCoordinates() + frame


@pytest.mark.parametrize("overground", [False, True])
def test_the_device_on_gait2354_has_the_projects_springs_at_the_trials_poses(patient, overground):
    """At the poses of the trial's run (its exported motion), the springs on gait2354 are the
    project's. Over ground (`--overground`) the same poses are moved forward at the walking
    speed, v·(t − t̄), and the anchors' frame follows its prescribed slider."""
    csv = read_csv(patient / "run.csv")
    mot, _ = read_mot(patient / "run.mot")
    g = json.load(open(patient / "gait.json"))
    strides = g["reference"]["source"]["strides_s"]
    t_ref = np.mean([t0 + 0.495 * (t1 - t0) for t0, t1 in strides])

    def travel(t):
        return g["belt_speed_m_s"] * (t - t_ref)

    name = "patient_overground.osim" if overground else "patient.osim"
    m, s = load(patient / name)
    cs = m.getCoordinateSet()
    fs = m.getForceSet()
    worst_l, worst_t = 0.0, 0.0
    assert len(mot["time"]) == len(csv["time"]) >= 50
    for r in range(len(mot["time"])):
        assert abs(mot["time"][r] - csv["time"][r]) < 1e-9
        for name, col in mot.items():
            if name == "time":
                continue
            c = cs.get(name)
            v = col[r] if name in ("pelvis_tx", "pelvis_ty", "pelvis_tz") else math.radians(col[r])
            if overground and name == "pelvis_tx":
                v += travel(mot["time"][r])
            c.setValue(s, v, False)
        if overground:
            frame = cs.get("device_frame_tx")
            value = frame.getPrescribedFunction().calcValue(osim.Vector(1, mot["time"][r]))
            assert abs(value - travel(mot["time"][r])) < 1e-12
            frame.setValue(s, value, False)
        m.realizeDynamics(s)
        for i in range(1, 7):
            v = fs.get(f"device_rod{i}_spring").getRecordValues(s)
            rec = np.array([v.get(j) for j in range(v.size())])
            ell = rec[3:6] - rec[9:12]
            length = np.linalg.norm(ell)
            tension = rec[6:9] @ ell / length  # Table 2 has no dampers
            lref, tref = csv[f"device.rod[{i}].length"][r], csv[f"device.rod[{i}].tension"][r]
            worst_l = max(worst_l, abs(length - lref) / np.max(np.abs(csv[f"device.rod[{i}].length"])))
            worst_t = max(worst_t, abs(tension - tref) / np.max(np.abs(csv[f"device.rod[{i}].tension"])))
    print(f"gait2354 (over ground: {overground}): spring lengths {worst_l:.3e}, tensions {worst_t:.3e} (relative)")
    assert worst_l <= 1e-6 and worst_t <= 1e-6, (worst_l, worst_t)


def test_into_refuses_a_model_without_pelvis_or_with_a_device_name(patient, cli_path, tmp_path):
    no_pelvis = tmp_path / "no_pelvis.osim"
    no_pelvis.write_text(GAIT2354.read_text().replace('<Body name="pelvis">', '<Body name="hips">'))
    taken = patient / "patient.osim"
    for model, words in ((no_pelvis, "no body named `pelvis`"), (taken, "device_rod1_mass")):
        out = subprocess.run([cli_path, "osim", "--into", model, "--gait", patient / "gait.json",
                              "--out", tmp_path / "x.osim"], capture_output=True, text=True)
        assert out.returncode == 1 and words in out.stderr, out.stderr
        assert len(out.stderr.strip().splitlines()) == 1
        assert not (tmp_path / "x.osim").exists()
    out = subprocess.run([cli_path, "osim", "--into", GAIT2354, "--out", tmp_path / "x.osim"],
                         capture_output=True, text=True)
    assert out.returncode == 1 and "--gait" in out.stderr


def test_the_exported_motion_names_its_zero_posture_and_what_it_does_not_move(patient):
    """OpenSim reads the motion's header facts as metadata (no warning); R̄ is the trial's."""
    table = osim.TimeSeriesTable(str(patient / "run.mot"))
    r_bar = json.load(open(patient / "gait.json"))["reference"]["source"]["zero_posture"]
    text = table.getTableMetaDataAsString("zero_posture")
    rows = [[float(x) for x in row.split()] for row in text.split(" (")[0].split(";")]
    assert np.max(np.abs(np.array(rows) - np.array(r_bar))) == 0.0
    assert "hip_rotation_r hip_rotation_l carry no data" in table.getTableMetaDataAsString("not_moved")
    assert osim.Storage(str(patient / "run.mot")).getSize() == table.getNumRows()
