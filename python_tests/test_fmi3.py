"""The FMI 3.0 FMUs (PelvicAssist-fmi3.fmu, HipController-fmi3.fmu) against their FMI 2.0 twins:
fmu_build writes both archives of each model from the same library. fmpy validates them against
the FMI 3.0 schema and runs them; the same run through either version gives the same numbers to
the bit, and both descriptions list the same variables with the same value references.

The FMUs are $PELVIC_FMU3 (default target/fmu/PelvicAssist-fmi3.fmu) and
$PELVIC_CONTROLLER_FMU3 (default target/fmu/HipController-fmi3.fmu); the FMI 2.0 ones are the
conftest's fixtures. The fixtures of this file are its own (a conftest of another branch may
define the same names)."""

import ctypes
import zipfile

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi3 import FMU3Slave, fmi3Discard, fmi3Error
from fmpy.validation import validate_fmu

from conftest import STRIDE, _built

ANGLES = ["pelvis.psi", "pelvis.theta", "pelvis.phi"]
# FMI 2.0 type → FMI 3.0 type of the same variable.
TYPES = {"Real": "Float64", "Integer": "Int32", "Boolean": "Boolean", "Enumeration": "Enumeration"}


@pytest.fixture(scope="module")
def fmu3_path() -> str:
    return _built("PELVIC_FMU3", "PelvicAssist-fmi3.fmu")


@pytest.fixture(scope="module")
def controller_fmu3_path() -> str:
    return _built("PELVIC_CONTROLLER_FMU3", "HipController-fmi3.fmu")


@pytest.fixture(scope="module")
def pairs(fmu_path, fmu3_path, controller_fmu_path, controller_fmu3_path):
    """(FMI 2.0, FMI 3.0) archive of each model."""
    return [(fmu_path, fmu3_path), (controller_fmu_path, controller_fmu3_path)]


def test_both_fmi3_fmus_validate(fmu3_path, controller_fmu3_path):
    for path in (fmu3_path, controller_fmu3_path):
        assert validate_fmu(path) == [], path
        md = read_model_description(path)
        assert md.fmiVersion == "3.0"
        assert md.coSimulation is not None
        assert md.instantiationToken, "an instantiationToken"


def test_same_variables_and_value_references_types_mapped(pairs):
    for fmi2_path, fmi3_path in pairs:
        md2, md3 = read_model_description(fmi2_path), read_model_description(fmi3_path)
        assert md2.modelName == md3.modelName
        assert md2.guid != md3.instantiationToken, "each version's token is its own text's"
        v2, v3 = md2.modelVariables, md3.modelVariables
        assert [v.name for v in v2] == [v.name for v in v3]
        assert [v.valueReference for v in v2] == [v.valueReference for v in v3]
        for a, b in zip(v2, v3):
            assert TYPES[a.type] == b.type, (a.name, a.type, b.type)
            assert (a.causality, a.variability, a.initial) == (b.causality, b.variability, b.initial), a.name
            assert a.start == b.start, a.name
            assert (a.min, a.max) == (b.min, b.max), a.name
            if a.type == "Enumeration":
                assert a.declaredType.name == b.declaredType.name, a.name
            elif b.type == "Float64":
                # FMI 3.0 gives the unit, display unit and nominal on a declared Float64Type
                # (the fmi crate refuses them on a variable); FMI 2.0 on the variable.
                t = b.declaredType
                assert b.unit is None and b.displayUnit is None and b.nominal is None, b.name
                assert (a.unit, a.displayUnit, a.nominal) == ((t.unit, t.displayUnit, t.nominal) if t else (None, None, None)), a.name
        types2 = {v.type for v in v2}
        assert "Real" in types2 and "Float64" in {v.type for v in v3}
        # The same outputs, by value reference.
        assert [o.variable.valueReference for o in md2.outputs] == [o.variable.valueReference for o in md3.outputs]


def test_the_pelvis_has_integers_and_enumerations_in_both_versions(fmu_path, fmu3_path):
    t2 = {v.name: v.type for v in read_model_description(fmu_path).modelVariables}
    t3 = {v.name: v.type for v in read_model_description(fmu3_path).modelVariables}
    assert t2["device.preset"] == "Enumeration" and t3["device.preset"] == "Enumeration"
    assert {"Real", "Enumeration"} <= set(t2.values())
    assert {"Float64", "Enumeration"} <= set(t3.values())


def test_cosimulation_agrees_with_fmi2_to_the_bit(fmu_path, fmu3_path):
    """Two gait cycles through fmpy, the same 1 ms steps: ψ, θ, φ identical."""
    runs = [
        simulate_fmu(p, fmi_type="CoSimulation", stop_time=2 * STRIDE, output_interval=1e-3, output=ANGLES)
        for p in (fmu_path, fmu3_path)
    ]
    r2, r3 = runs
    assert len(r3) == len(r2) == round(2 * STRIDE / 1e-3) + 1
    assert np.array_equal(r2["time"], r3["time"])
    for name in ANGLES:
        assert np.array_equal(r2[name], r3[name]), (name, np.abs(r2[name] - r3[name]).max())
        assert np.all(np.isfinite(r3[name])) and np.ptp(r3[name]) > 1e-3, name


def test_model_exchange_agrees_with_fmi2_to_the_bit(fmu_path, fmu3_path):
    """The same fmpy solver on both versions' Model Exchange interface: identical calls, identical
    numbers."""
    md3 = read_model_description(fmu3_path)
    assert md3.modelExchange is not None and md3.numberOfContinuousStates > 0
    r2, r3 = (
        simulate_fmu(p, fmi_type="ModelExchange", stop_time=STRIDE, output_interval=1e-3, output=ANGLES)
        for p in (fmu_path, fmu3_path)
    )
    assert np.array_equal(r2["time"], r3["time"])
    for name in ANGLES:
        assert np.array_equal(r2[name], r3[name]), name


def test_the_controller_runs_the_same_in_both_versions(controller_fmu_path, controller_fmu3_path):
    md = read_model_description(controller_fmu3_path)
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    inputs = [v for v in md.modelVariables if v.causality == "input"]
    assert outputs and inputs
    # A constant offset of the first input: the law's outputs respond, the same in both.
    signal = np.array([(0.0, 0.01), (1.0, 0.01)], dtype=[("time", np.float64), (inputs[0].name, np.float64)])
    r2, r3 = (
        simulate_fmu(p, fmi_type="CoSimulation", stop_time=0.1, output_interval=0.01, input=signal, output=outputs)
        for p in (controller_fmu_path, controller_fmu3_path)
    )
    for name in outputs:
        assert np.array_equal(r2[name], r3[name]), name
    assert any(np.any(r3[name] != 0.0) for name in outputs)


def test_platform_folders_and_the_same_library(pairs):
    """FMI 2.0 folders in the FMI 2.0 archive, FMI 3.0 platform tuples in the FMI 3.0 one, the
    same bytes in each folder pair; the same resources and documentation."""
    tuple_of = {"linux64": "x86_64-linux", "win64": "x86_64-windows", "aarch64-linux": "aarch64-linux",
                "darwin64": "x86_64-darwin", "linux32": "x86-linux", "win32": "x86-windows"}
    for fmi2_path, fmi3_path in pairs:
        with zipfile.ZipFile(fmi2_path) as z2, zipfile.ZipFile(fmi3_path) as z3:
            bins2 = [n for n in z2.namelist() if n.startswith("binaries/")]
            bins3 = [n for n in z3.namelist() if n.startswith("binaries/")]
            assert bins2 and len(bins2) == len(bins3)
            for n in bins2:
                folder, lib = n.split("/")[1:]
                m = f"binaries/{tuple_of[folder]}/{lib}"
                assert m in bins3, (m, bins3)
                assert z2.read(n) == z3.read(m), f"{n} and {m} are one library"
            assert "binaries/linux64" not in {n.rsplit("/", 1)[0] for n in bins3}
            rest2 = sorted(n for n in z2.namelist() if not n.startswith(("binaries/", "modelDescription.xml")))
            rest3 = sorted(n for n in z3.namelist() if not n.startswith(("binaries/", "modelDescription.xml")))
            assert rest2 == rest3
            for n in rest2:
                assert z2.read(n) == z3.read(n), n


def test_fmi3_state_machine_through_fmpy(fmu3_path, tmp_path):
    """fmpy's low-level FMI 3.0 API: an illegal call is fmi3Error with a message, the FMU is
    then in Terminated (values readable, reset works), and a run after the reset steps."""
    md = read_model_description(fmu3_path)
    d = tmp_path / "u"
    with zipfile.ZipFile(fmu3_path) as z:
        z.extractall(d)
    messages = []
    s = FMU3Slave(guid=md.instantiationToken, unzipDirectory=str(d), modelIdentifier="PelvicAssist",
                  instanceName="sm")
    s.instantiate(logMessage=lambda env, status, category, message: messages.append((status, message)))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    with pytest.raises(FMICallException) as e:
        s.doStep(currentCommunicationPoint=0.0, communicationStepSize=1e-3)
    assert e.value.status == fmi3Error
    assert any(b"fmi3DoStep: illegal call sequence" in m for _, m in messages), messages
    with pytest.raises(FMICallException):
        s.getFloat32([vr["pelvis.psi"]])
    assert any(b"no Float32 variables" in m for _, m in messages), messages
    s.reset()
    s.enterInitializationMode(startTime=0.0, stopTime=STRIDE)
    s.exitInitializationMode()
    t, h = 0.0, 0.0072
    for _ in range(10):
        s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        t += h
    assert np.isfinite(s.getFloat64([vr["pelvis.psi"]])[0])
    assert s.getFloat64([vr["time"]])[0] == pytest.approx(t, abs=1e-12)
    s.terminate()
    s.freeInstance()


def test_a_divergence_is_discard_with_terminate_simulation(fmu3_path, tmp_path):
    """Without device or ability the pelvis diverges within a stride: fmi3DoStep returns
    fmi3Discard with terminateSimulation = true, no event, no early return and the time reached
    (fmpy's wrapper raises on a discard, so the C function is called directly)."""
    md = read_model_description(fmu3_path)
    with zipfile.ZipFile(fmu3_path) as z:
        z.extractall(tmp_path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    s = FMU3Slave(guid=md.instantiationToken, unzipDirectory=str(tmp_path), modelIdentifier="PelvicAssist",
                  instanceName="diverge")
    s.instantiate(logMessage=lambda *a: None)
    s.setInt64([vr["device.preset"]], [1])
    s.enterInitializationMode(startTime=0.0)
    s.exitInitializationMode()
    do_step = s.dll.fmi3DoStep
    do_step.argtypes = [ctypes.c_void_p, ctypes.c_double, ctypes.c_double, ctypes.c_bool,
                        *[ctypes.POINTER(ctypes.c_bool)] * 3, ctypes.POINTER(ctypes.c_double)]
    do_step.restype = ctypes.c_int
    t, h = 0.0, 0.0072
    while t < STRIDE:
        event, terminate, early, last = (ctypes.c_bool(True), ctypes.c_bool(False), ctypes.c_bool(True),
                                         ctypes.c_double(-1.0))
        status = do_step(s.component, t, h, False, ctypes.byref(event), ctypes.byref(terminate),
                         ctypes.byref(early), ctypes.byref(last))
        if status != 0:
            break
        assert not (event.value or early.value or terminate.value)
        assert last.value == pytest.approx(t + h, abs=1e-12)
        t += h
    assert status == fmi3Discard, status
    assert terminate.value and not event.value and not early.value
    assert 0.0 < last.value <= t + h
    # No step after a discard; values stay readable for diagnostics.
    with pytest.raises(FMICallException):
        s.doStep(currentCommunicationPoint=last.value, communicationStepSize=h)
    s.freeInstance()
