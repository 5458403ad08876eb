"""fmpy's validator finds no problem, and the model description says what the FMU does."""

import zipfile

from fmpy.validation import validate_fmu


def test_validate_fmu_reports_no_problem(fmu_path):
    assert validate_fmu(fmu_path) == []


def test_archive_layout(fmu_path):
    with zipfile.ZipFile(fmu_path) as z:
        names = set(z.namelist())
        assert {
            "modelDescription.xml",
            "binaries/linux64/PelvicAssist.so",
            "documentation/index.html",
            "resources/design_table2.json",
        } <= names
        assert all("\\" not in n for n in names)
        assert all(i.compress_type == zipfile.ZIP_DEFLATED for i in z.infolist())


def test_model_description(model_description):
    md = model_description
    cs = md.coSimulation
    assert md.fmiVersion == "2.0" and md.modelExchange.modelIdentifier == "PelvicAssist"
    assert cs.modelIdentifier == "PelvicAssist"
    assert cs.canHandleVariableCommunicationStepSize
    assert cs.canGetAndSetFMUstate and cs.canSerializeFMUstate
    v = {x.name: x for x in md.modelVariables}
    design = [n for n in v if n.startswith("device.rod[") and v[n].causality == "parameter"]
    assert len(design) + 1 == 61  # 9 per rod + a damper per rod + device.f_g
    dampers = [n for n in design if n.endswith("].c")]
    assert len(dampers) == 6 and all(v[n].start == "0.0" and v[n].variability == "tunable" for n in dampers)
    assert all(v[n].valueReference > v["stance.reach_ratio"].valueReference for n in dampers)
    assert v["device.f_g"].start == "675.6" and v["device.f_g"].variability == "tunable"
    assert v["device.rod[1].beta"].variability == "fixed"
    assert v["device.rod[1].beta"].unit == "rad" and v["device.rod[1].beta"].displayUnit == "deg"
    assert v["input.hip_torque_x"].causality == "input"
    assert v["stance.side"].type == "Enumeration"
    assert {c.name for c in md.logCategories} == {"logStatusError", "logStatusWarning", "logFmiCall", "logEvents"}


def test_fmutool_check_finds_no_problem(fmu_path):
    """fmu-manipulation-toolbox's `fmutool -check`: generic conformity and semantic checks
    against FMI 2.0 (an independent checker next to fmpy's validator)."""
    import subprocess
    import sys
    from pathlib import Path

    fmutool = Path(sys.executable).parent / "fmutool"
    assert fmutool.is_file(), "fmutool not installed: pip install -r python_tests/requirements.txt"
    r = subprocess.run([str(fmutool), "-input", fmu_path, "-check"], capture_output=True, text=True, timeout=300)
    log = r.stdout + r.stderr
    assert r.returncode == 0, log
    assert "seems to be compliant with FMI-2.0" in log and "No semantic error" in log, log
    assert not any(line.startswith(("ERROR", "WARNING")) for line in log.splitlines()), log
