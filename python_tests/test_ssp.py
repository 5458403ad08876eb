"""The SSP system PelvicAssistHipControl.ssp: HipController.fmu (a patient's stance-hip
controller, a·τ_d + PD on the pelvis angles) coupled to PelvicAssist.fmu.

fmpy's `simulate_ssp` runs the system; a loop closed by hand with fmpy's FMU2Slave and the
control law written out in numpy checks it; the .ssd and its parameter set are validated
against the SSP 1.0 schemas shipped with fmpy. `simulate_ssp` does not apply the .ssd's
ParameterBindings, so the parameter set is read with `read_ssd` and applied by hand. The .ssd
also holds what OMSimulator needs to import it (its fixed-step master annotation on the root
system, no root children it refuses): checked here against OMSimulator's rules, since
OMSimulator itself cannot be installed here (docs/FMU.md, "Running the SSP in OMSimulator").
"""

import os
import re
import zipfile

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave, fmi2Discard
from fmpy.ssp.ssd import Parameter, ParameterSet, read_ssd
from fmpy.ssp.simulation import simulate_ssp
from fmpy.validation import validate_fmu
from lxml import etree

from conftest import STRIDE

import fmpy.ssp

SCHEMA = os.path.join(os.path.dirname(fmpy.ssp.__file__), "schema")
ANGLES = ["psi", "theta", "phi"]
AXIS_OF_ANGLE = {"psi": "z", "theta": "y", "phi": "x"}  # ψ about Z, θ ≈ Y, φ ≈ X
H = STRIDE / 400  # s, the system's communication step (docs/FMU.md: ≤ T/300)
PELVIS, CONTROLLER = "pelvis", "controller"
SSD_NS = "http://ssp-standard.org/SSP1/SystemStructureDescription"
SSC_NS = "http://ssp-standard.org/SSP1/SystemStructureCommon"
# OMSimulator's namespace for its vendor annotation (what it declares as xmlns:oms, its oms.xsd).
OMS_NS = "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd"


@pytest.fixture(scope="session")
def controller_md(controller_fmu_path):
    return read_model_description(controller_fmu_path)


@pytest.fixture(scope="session")
def controller_unzipped(controller_fmu_path):
    d = extract(controller_fmu_path)
    yield d
    import shutil

    shutil.rmtree(d, ignore_errors=True)


def start_values(md):
    return {v.name: float(v.start) for v in md.modelVariables if v.causality == "parameter" and v.type == "Real"}


def slave(md, unzipped, name):
    s = FMU2Slave(
        guid=md.guid, unzipDirectory=unzipped, modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name
    )
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    return s


# ---------------------------------------------------------------------------------------------
# The controller FMU on its own.


def test_controller_fmu_validates(controller_fmu_path, controller_md):
    assert validate_fmu(controller_fmu_path) == []
    md = controller_md
    assert md.fmiVersion == "2.0" and md.modelExchange is None
    assert md.coSimulation.modelIdentifier == "HipController"
    assert md.coSimulation.canGetAndSetFMUstate and md.coSimulation.canSerializeFMUstate
    v = {x.name: x for x in md.modelVariables}
    assert v["gain.kp_phi"].unit == "N.m/rad" and v["gain.kd_phi"].unit == "N.m.s/rad"
    assert v["pelvis.psi"].causality == "input" and v["pelvis.psi"].unit == "rad"
    assert v["hip.torque_x"].causality == "output" and v["hip.torque_x"].unit == "N.m"
    with zipfile.ZipFile(controller_fmu_path) as z:
        assert "binaries/linux64/HipController.so" in z.namelist()


def test_controller_law_is_feedforward_plus_pd(controller_md, controller_unzipped):
    """The outputs against the law written out here, for random inputs and gains."""
    md = controller_md
    vr = {v.name: v.valueReference for v in md.modelVariables}
    rng = np.random.default_rng(7)
    s = slave(md, controller_unzipped, "law")
    a = 0.37
    kp = dict(zip(ANGLES, rng.uniform(100, 1e4, 3)))
    kd = dict(zip(ANGLES, rng.uniform(10, 1e3, 3)))
    s.setReal([vr["subject.ability"]], [a])
    s.setReal([vr[f"gain.kp_{j}"] for j in ANGLES], [kp[j] for j in ANGLES])
    s.setReal([vr[f"gain.kd_{j}"] for j in ANGLES], [kd[j] for j in ANGLES])
    s.enterInitializationMode()
    s.exitInitializationMode()
    for k in range(5):
        x = {}
        for j in ANGLES:
            for n in (f"pelvis.{j}", f"pelvis.{j}_dot", f"reference.{j}", f"reference.{j}_dot"):
                x[n] = rng.normal(0, 0.3)
        for c in "xyz":
            x[f"hip.torque_needed_{c}"] = rng.normal(0, 50)
        s.setReal([vr[n] for n in x], list(x.values()))
        s.doStep(currentCommunicationPoint=k * 0.1, communicationStepSize=0.1)
        tau = dict(zip("xyz", s.getReal([vr[f"hip.torque_{c}"] for c in "xyz"])))
        for j in ANGLES:
            c = AXIS_OF_ANGLE[j]
            want = a * x[f"hip.torque_needed_{c}"] + (
                kp[j] * (x[f"reference.{j}"] - x[f"pelvis.{j}"])
                + kd[j] * (x[f"reference.{j}_dot"] - x[f"pelvis.{j}_dot"])
            )
            assert tau[c] == pytest.approx(want, rel=1e-14, abs=1e-12), (j, tau[c], want)
    s.terminate()
    s.freeInstance()


# ---------------------------------------------------------------------------------------------
# The .ssp: layout, schemas, connections, parameter set.


def ssd_tree(ssp_path):
    with zipfile.ZipFile(ssp_path) as z:
        return etree.fromstring(z.read("SystemStructure.ssd"))


def test_ssp_layout_and_schemas(ssp_path, fmu_path, controller_fmu_path):
    with zipfile.ZipFile(ssp_path) as z:
        names = set(z.namelist())
        assert {
            "SystemStructure.ssd",
            "resources/PelvicAssist.fmu",
            "resources/HipController.fmu",
            "resources/PelvicAssistHipControl.ssv",
        } <= names
        # The FMUs inside are the ones fmu_build wrote beside the .ssp.
        assert z.read("resources/PelvicAssist.fmu") == open(fmu_path, "rb").read()
        assert z.read("resources/HipController.fmu") == open(controller_fmu_path, "rb").read()
        ssv = etree.fromstring(z.read("resources/PelvicAssistHipControl.ssv"))
    for tree, xsd in [(ssd_tree(ssp_path), "SystemStructureDescription.xsd"), (ssv, "SystemStructureParameterValues.xsd")]:
        schema = etree.XMLSchema(file=os.path.join(SCHEMA, xsd))
        assert schema.validate(tree), schema.error_log
    read_ssd(ssp_path, validate=True)  # fmpy's own reader validates as well


def q(ns, name):
    return f"{{{ns}}}{name}"


def test_root_holds_only_what_omsimulator_accepts(ssp_path):
    """OMSimulator refuses any child of SystemStructureDescription but System, Units,
    Enumerations and DefaultExperiment ("wrong xml schema detected"): no top-level Annotations."""
    root = ssd_tree(ssp_path)
    allowed = {q(SSD_NS, n) for n in ("System", "Units", "Enumerations", "DefaultExperiment")}
    children = [c.tag for c in root if isinstance(c.tag, str)]
    assert children and set(children) <= allowed, children
    assert children.count(q(SSD_NS, "System")) == 1


def system_annotations(ssp_path):
    system = ssd_tree(ssp_path).find(q(SSD_NS, "System"))
    return system.findall(f"{q(SSD_NS, 'Annotations')}/{q(SSC_NS, 'Annotation')}")


def test_root_system_carries_omsimulators_fixed_step_master(ssp_path):
    """OMSimulator takes the system type from the first ssc:Annotation of the root system, of
    type org.openmodelica, and matches its elements by their prefixed names (oms:Annotations/
    oms:SimulationInformation/oms:FixedStepMaster): a fixed-step master ("oms-ma") stepping at
    the communication step the runs here use, T/400. The attributes are those oms.xsd declares
    for FixedStepMaster (stepSize and relativeTolerance as xs:decimal: no exponent)."""
    annotations = system_annotations(ssp_path)
    # OpenModelica's first (OMSimulator reads no other), the coupling note second.
    assert [a.get("type") for a in annotations] == ["org.openmodelica", "org.pelvic-assist.coupling"]
    first, note = annotations
    (oms,) = first
    assert (oms.prefix, oms.tag) == ("oms", q(OMS_NS, "Annotations"))
    (info,) = oms
    assert (info.prefix, info.tag) == ("oms", q(OMS_NS, "SimulationInformation"))
    (master,) = info
    assert (master.prefix, master.tag) == ("oms", q(OMS_NS, "FixedStepMaster"))
    assert set(master.attrib) == {"description", "stepSize", "relativeTolerance"}
    assert master.get("description") == "oms-ma"
    decimal = re.compile(r"^[+-]?(\d+(\.\d*)?|\.\d+)$")
    assert decimal.match(master.get("stepSize")) and decimal.match(master.get("relativeTolerance"))
    assert float(master.get("stepSize")) == H == 1.44 / 400
    assert 0 < float(master.get("relativeTolerance")) <= 1e-3
    (coupling,) = note
    assert float(coupling.get("communicationStepSize")) == H


def test_attribute_values_are_escaped(ssp_path):
    """In the raw .ssd and .ssv every attribute value is escaped: no '<', no '&' but an entity,
    and no tab, newline or carriage return (a parser would read those back as spaces). The
    .ssd's texts do hold characters XML escapes (the apostrophe of "patient's")."""
    entity = re.compile(r"&(lt|gt|amp|quot|apos|#[0-9]+|#x[0-9a-fA-F]+);")
    with zipfile.ZipFile(ssp_path) as z:
        docs = [z.read(n).decode("utf-8") for n in ("SystemStructure.ssd", "resources/PelvicAssistHipControl.ssv")]
    values = []
    for text in docs:
        for tag in re.findall(r"<[A-Za-z][^>]*>", text):
            values += re.findall(r'\s[\w:.-]+="([^"]*)"', tag)
    assert len(values) > 100
    for v in values:
        assert not re.search(r"[<\t\n\r]", v), v
        assert all(entity.match(v, m.start()) for m in re.finditer("&", v)), v
    system = ssd_tree(ssp_path).find(q(SSD_NS, "System"))
    assert "patient's stance-hip controller" in system.get("description")


def test_connections_join_outputs_to_inputs_of_equal_unit(ssp_path, model_description, controller_md):
    """Every connection runs from an output to an input of the named FMUs, units equal; every
    controller input and every pelvis hip-torque input is driven exactly once."""
    ssd = read_ssd(ssp_path)
    comps = {c.name: c for c in ssd.system.elements}
    assert {c.source for c in comps.values()} == {"resources/PelvicAssist.fmu", "resources/HipController.fmu"}
    md = {PELVIS: model_description, CONTROLLER: controller_md}
    var = {k: {v.name: v for v in m.modelVariables} for k, m in md.items()}
    ends = []
    for c in ssd.system.connections:
        a = var[c.startElement][c.startConnector]
        b = var[c.endElement][c.endConnector]
        assert (a.causality, b.causality) == ("output", "input"), (c.startConnector, c.endConnector)
        assert a.unit == b.unit and a.unit in ("rad", "rad/s", "N.m")
        ends.append((c.endElement, c.endConnector))
    assert len(ends) == len(set(ends))
    controller_inputs = {n for n, v in var[CONTROLLER].items() if v.causality == "input"}
    assert {n for e, n in ends if e == CONTROLLER} == controller_inputs
    assert {n for e, n in ends if e == PELVIS} == {f"input.hip_torque_{c}" for c in "xyz"}
    # Each controller output drives the pelvis input of the same axis.
    for c in ssd.system.connections:
        if c.endElement == PELVIS:
            assert c.startConnector == "hip.torque_" + c.endConnector[-1]
    # The coupling note on the root system says why the pelvis FMU's ability is 0.
    notes = [a for a in system_annotations(ssp_path) if a.get("type") == "org.pelvic-assist.coupling"]
    assert len(notes) == 1, "the root system has no coupling note"
    text = etree.tostring(notes[0], encoding="unicode")
    assert "not counted twice" in text and "pelvis.subject.ability" in text


def read_parameter_set(ssp_path):
    ssd = read_ssd(ssp_path)
    (binding,) = ssd.system.parameterBindings
    (ps,) = binding.parameterValues
    return ps


def test_parameter_set_gives_the_intended_start_values(
    ssp_path, model_description, unzipped, controller_md, controller_unzipped
):
    """Applied to fresh instances, the parameter set leaves the pelvis FMU's ability 0 (even
    over another value) and gives the controller the ability and gains of its own start values
    (so the FMU defaults and the .ssd describe the same system); every name is a parameter."""
    ps = read_parameter_set(ssp_path)
    values = {p.name: float(p.value) for p in ps.parameters}
    assert values[f"{PELVIS}.subject.ability"] == 0.0
    ctrl_start = start_values(controller_md)
    assert {n: x for n, x in values.items() if n.startswith(CONTROLLER + ".")} == {
        f"{CONTROLLER}.{n}": x for n, x in ctrl_start.items()
    }
    assert 0.0 < values[f"{CONTROLLER}.subject.ability"] <= 1.0
    md = {PELVIS: (model_description, unzipped), CONTROLLER: (controller_md, controller_unzipped)}
    for comp, (m, d) in md.items():
        vars_ = {v.name: v for v in m.modelVariables}
        s = slave(m, d, comp)
        if comp == PELVIS:
            s.setReal([vars_["subject.ability"].valueReference], [0.9])
        mine = {n.split(".", 1)[1]: x for n, x in values.items() if n.split(".", 1)[0] == comp}
        for n in mine:
            assert vars_[n].causality == "parameter", n
        s.setReal([vars_[n].valueReference for n in mine], list(mine.values()))
        s.enterInitializationMode()
        s.exitInitializationMode()
        got = s.getReal([vars_[n].valueReference for n in mine])
        assert dict(zip(mine, got)) == mine
        s.terminate()
        s.freeInstance()


# ---------------------------------------------------------------------------------------------
# Running the system.


def tracking(r):
    """Tracking errors (rad) per angle, columns ψ, θ, φ."""
    return np.stack([r[f"pelvis.pelvis.{j}"] - r[f"pelvis.reference.{j}"] for j in ANGLES], axis=1)


def widths(md):
    s = start_values(md)
    return np.array([s[f"objective.width_{j}"] for j in ANGLES])


def test_closed_loop_stays_in_the_tunnel_for_20_cycles(ssp_path, model_description):
    ps = read_parameter_set(ssp_path)
    r = simulate_ssp(ssp_path, stop_time=20 * STRIDE - H / 2, step_size=H, parameter_set=ps)
    assert len(r) == 8000 and r["time"][-1] + H == pytest.approx(20 * STRIDE)
    worst = np.abs(tracking(r)).max(axis=0) / widths(model_description)
    assert np.all(worst < 1.0), worst
    assert np.all(worst > 0.05), "the loop does something: the errors are not zero"


def test_open_loop_diverges(ssp_path):
    """Gains 0: the patient's a·τ_d alone, with the Table 2 device, lets the pelvis diverge."""
    ps = read_parameter_set(ssp_path)
    zero = [
        Parameter(name=p.name, type="Real", value="0.0" if ".gain." in p.name else p.value) for p in ps.parameters
    ]
    assert sum(".gain." in p.name for p in zero) == 6
    with pytest.raises(FMICallException) as ex:
        simulate_ssp(ssp_path, stop_time=20 * STRIDE - H / 2, step_size=H, parameter_set=ParameterSet(parameters=zero))
    assert ex.value.status == fmi2Discard


def hand_loop(md, unzipped, gains, h, cycles):
    """The loop closed by hand: the pelvis FMU and the control law in numpy, exchanging values
    as simulate_ssp does (both step from the values of the last exchange, then exchange)."""
    vr = {v.name: v.valueReference for v in md.modelVariables}
    s = slave(md, unzipped, "hand")
    s.enterInitializationMode()
    s.exitInitializationMode()
    a = gains["subject.ability"]
    kp = np.array([gains[f"gain.kp_{j}"] for j in ANGLES])
    kd = np.array([gains[f"gain.kd_{j}"] for j in ANGLES])
    q = [vr[f"pelvis.{j}"] for j in ANGLES]
    qd = [vr[f"pelvis.{j}_dot"] for j in ANGLES]
    r = [vr[f"reference.{j}"] for j in ANGLES]
    rd = [vr[f"reference.{j}_dot"] for j in ANGLES]
    tn = [vr[f"hip.torque_needed_{AXIS_OF_ANGLE[j]}"] for j in ANGLES]
    tq = [vr[f"input.hip_torque_{AXIS_OF_ANGLE[j]}"] for j in ANGLES]
    u = np.zeros(3)  # the pelvis input of this step
    y = {k: np.zeros(3) for k in "q qd r rd tn".split()}  # the controller's inputs
    rows = []
    time, stop = 0.0, cycles * STRIDE - h / 2
    while time < stop:
        s.setReal(tq, list(u))
        out = a * y["tn"] + (kp * (y["r"] - y["q"]) + kd * (y["rd"] - y["qd"]))
        s.doStep(currentCommunicationPoint=time, communicationStepSize=h)
        y = {k: np.array(s.getReal(v)) for k, v in zip(y, [q, qd, r, rd, tn])}
        u = out
        rows.append(y["q"])
        time += h
    s.terminate()
    s.freeInstance()
    return np.array(rows)


def test_ssp_run_agrees_with_the_loop_closed_by_hand(ssp_path, model_description, unzipped, controller_md):
    cycles = 3
    r = simulate_ssp(ssp_path, stop_time=cycles * STRIDE - H / 2, step_size=H)
    ssp_q = np.stack([r[f"pelvis.pelvis.{j}"] for j in ANGLES], axis=1)
    hand_q = hand_loop(model_description, unzipped, start_values(controller_md), H, cycles)
    assert hand_q.shape == ssp_q.shape == (1200, 3)
    np.testing.assert_allclose(ssp_q, hand_q, rtol=1e-12, atol=1e-14)
    # Not trivially equal: the loop moves the pelvis.
    assert np.abs(ssp_q).max() > 0.01


def test_coupling_error_is_first_order_in_the_step(ssp_path):
    """Halving the step at least halves the difference between runs, and not much more than
    that (the torque is sampled and held with one step of delay: an O(h) coupling error, ratio
    2.45 measured between T/400 → T/800 and T/800 → T/1600); docs/FMU.md tabulates it."""
    cycles = 2

    def angles(div):
        h = STRIDE / div
        r = simulate_ssp(ssp_path, stop_time=cycles * STRIDE - h / 2, step_size=h)
        q = np.stack([r[f"pelvis.pelvis.{j}"] for j in ANGLES], axis=1)
        return q[div // 100 - 1 :: div // 100]  # at multiples of T/100

    q400, q800, q1600 = angles(400), angles(800), angles(1600)
    d1 = np.abs(q400 - q800).max()
    d2 = np.abs(q800 - q1600).max()
    assert 1.8 < d1 / d2 < 3.5, (d1, d2)
