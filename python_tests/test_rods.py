"""FMUs of 1 and 8 rods (`cargo run --release -p fmu_build -- --rods n`): the six-rod FMU's
shared library with the model description of n rods. fmpy's validator and fmutool check them,
and fmpy's runs (FMI 2.0 and 3.0 Co-Simulation) of an n-rod design agree with the command line
`pelvic-assist simulate` of the same design file, fmpy's CVode on their Model Exchange with
`simulate --max-step 1e-4` of it.

The archives are $PELVIC_FMU_RODS1 / $PELVIC_FMU_RODS8, else PelvicAssist-rods<n>.fmu beside
the six-rod FMU (conftest's fmu_path), their FMI 3.0 twins PelvicAssist-rods<n>-fmi3.fmu.
"""

import json
import os
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

from conftest import STEP, STRIDE
from test_simulation import ROD_KEYS, run_cli

COUNTS = [1, 8]


def rods_fmu(fmu_path: str, n: int, fmi3: bool = False) -> str:
    p = os.environ.get(f"PELVIC_FMU_RODS{n}")
    p = Path(p) if p else Path(fmu_path).with_name(f"PelvicAssist-rods{n}.fmu")
    if fmi3:
        p = p.with_name(p.stem + "-fmi3.fmu")
    if not p.is_file():
        raise FileNotFoundError(f"{p} not found: build it with `cargo run --release -p fmu_build -- --rods {n}` (or set PELVIC_FMU_RODS{n})")
    return str(p)


def design(fmu: str, n: int) -> dict:
    """An n-rod design whose every rod acts: the archive's design resource (Table 2 cut to n
    rods, or padded with inactive ones), rods past six copies of rods 1 and 2 turned round and
    raised, a damper on the last rod, f_g = 600 N."""
    with zipfile.ZipFile(fmu) as z:
        d = json.loads(z.read("resources/design_table2.json"))
    assert len(d["rods"]) == n
    for i in range(6, n):
        r = dict(d["rods"][i - 6])
        r["beta_rad"] = -r["beta_rad"]
        r["z_o_m"] += 0.2
        d["rods"][i] = r
    d["rods"][n - 1]["c_n_s_per_m"] = 20.0
    d["f_g_N"] = 600.0
    return d


def start_values(d: dict, ability: float) -> dict:
    start = {"device.f_g": d["f_g_N"], "subject.ability": ability}
    for i, rod in enumerate(d["rods"]):
        for key, name in {**ROD_KEYS, "c_n_s_per_m": "c"}.items():
            if key in rod:
                start[f"device.rod[{i + 1}].{name}"] = rod[key]
    return start


@pytest.mark.parametrize("n", COUNTS)
@pytest.mark.parametrize("fmi3", [False, True])
def test_rods_fmus_validate_and_describe_n_rods(fmu_path, n, fmi3):
    p = rods_fmu(fmu_path, n, fmi3)
    assert validate_fmu(p) == []
    md = read_model_description(p)
    names = {v.name for v in md.modelVariables}
    assert {f"device.rod[{k}].{q}" for k in range(1, n + 1) for q in ("k", "c", "x_o")} <= names
    assert f"device.rod[{n + 1}].k" not in names
    assert f"device.rod[{n}].length" in names
    six = read_model_description(fmu_path)
    assert md.guid != six.guid
    word = "six" if n == 6 else str(n)
    assert f"with {word} spring–mass rod" in md.description


def test_fmutool_checks_the_eight_rod_fmu(fmu_path):
    fmutool = Path(sys.executable).parent / "fmutool"
    assert fmutool.is_file(), "fmutool not installed: pip install -r python_tests/requirements.txt"
    r = subprocess.run([str(fmutool), "-input", rods_fmu(fmu_path, 8), "-check"], capture_output=True, text=True, timeout=300)
    log = r.stdout + r.stderr
    assert r.returncode == 0, log
    assert "seems to be compliant with FMI-2.0" in log and "No semantic error" in log, log


@pytest.mark.parametrize("n", COUNTS)
def test_rods_fmus_simulate_as_the_cli(fmu_path, cli_path, tmp_path, n):
    """One FMU of each count after the other in this process (each archive loads its own copy
    of the library), FMI 2.0 and 3.0, against `simulate --design` of the same file."""
    fmu = rods_fmu(fmu_path, n)
    d = design(fmu, n)
    path = tmp_path / f"rods{n}.json"
    path.write_text(json.dumps(d))
    ability, cycles = 0.3, 1  # (the 1-rod design diverges in its second cycle)
    cli = run_cli(cli_path, tmp_path, str(path), ability, None, cycles)
    columns = ["pelvis.psi", "pelvis.theta", "pelvis.phi", "pelvis.psi_dot", "objective.value",
               "device.moment_y", f"device.rod[{n}].length", f"device.rod[{n}].tension", "hip.force_z"]
    for p in (fmu, rods_fmu(fmu_path, n, fmi3=True)):
        res = simulate_fmu(p, fmi_type="CoSimulation", stop_time=cycles * STRIDE, output_interval=STEP,
                           start_values=start_values(d, ability), output=columns)
        assert len(res) == len(cli["time"]), p
        np.testing.assert_allclose(res["time"], cli["time"], rtol=0, atol=1e-12)
        for name in columns:
            np.testing.assert_allclose(res[name], cli[name], rtol=1e-9, atol=1e-9, err_msg=f"{p}: {name}")
    # The last rod acts: without it the run differs.
    assert np.abs(cli[f"device.rod[{n}].tension"]).max() > 1.0


def cli_converged(cli_path, tmp_path, design_path, ability, cycles):
    """`simulate` of the design file with RK4 at max_step 1e-4 s (its error is then ~1e-12 rad
    per cycle, as in test_model_exchange.py), its rows at the output grid STEP."""
    out = tmp_path / "cli-fine.csv"
    subprocess.run([cli_path, "simulate", "--design", str(design_path), "--ability", str(ability), "--cycles",
                    str(cycles), "--max-step", "1e-4", "--out", str(out)], check=True, capture_output=True, text=True)
    with open(out) as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(out, delimiter=",", skiprows=1, ndmin=2)
    t = data[:, 0]
    k = np.round(t / STEP)
    keep = np.isclose(t, k * STEP, rtol=0, atol=1e-9)
    return {name: data[keep, j] for j, name in enumerate(header)}


@pytest.mark.parametrize("n", COUNTS)
@pytest.mark.parametrize("fmi3", [False, True])
def test_rods_fmus_model_exchange_with_cvode_agrees_with_the_cli(fmu_path, cli_path, tmp_path, n, fmi3):
    """Model Exchange of the n-rod FMU (FMI 2.0 and 3.0): its description offers it with 7
    states and 3 + n event indicators, and fmpy's CVode (rtol 1e-10) on it agrees with
    `simulate --max-step 1e-4` of the same design file to 1e-7 rad at every output point (1e-9 rad seen)."""
    fmu = rods_fmu(fmu_path, n, fmi3)
    md = read_model_description(fmu)
    assert md.modelExchange is not None and md.modelExchange.modelIdentifier == "PelvicAssist"
    assert md.numberOfContinuousStates == 7
    # One per angle (the divergence limit), one per rod (the 1 mm collapse).
    indicators = md.numberOfEventIndicators if not fmi3 else len(md.eventIndicators)
    assert indicators == 3 + n
    d = design(rods_fmu(fmu_path, n), n)
    path = tmp_path / f"rods{n}.json"
    path.write_text(json.dumps(d))
    ability, cycles = 0.3, 1  # (the 1-rod design diverges in its second cycle)
    cli = cli_converged(cli_path, tmp_path, path, ability, cycles)
    assert len(cli["time"]) == round(cycles * STRIDE / STEP) + 1
    angles = ["pelvis.psi", "pelvis.theta", "pelvis.phi"]
    res = simulate_fmu(fmu, fmi_type="ModelExchange", stop_time=cycles * STRIDE, relative_tolerance=1e-10,
                       output_interval=STEP, start_values=start_values(d, ability),
                       output=angles + ["objective.value"])
    # The rows at the output grid (fmpy also records each event's time twice).
    t = res["time"]
    k = np.round(t / STEP)
    keep = np.isclose(t, k * STEP, rtol=0, atol=1e-9)
    _, first = np.unique(k[keep], return_index=True)
    res = res[keep][first]
    assert len(res) == len(cli["time"])
    np.testing.assert_allclose(res["time"], cli["time"], rtol=0, atol=1e-9)
    worst = max(np.abs(res[a] - cli[a]).max() for a in angles)
    print(f"{n} rods, FMI {'3.0' if fmi3 else '2.0'}: CVode on ME vs simulate --max-step 1e-4: {worst:.3e} rad")
    assert worst <= 1e-7
    assert max(np.abs(cli[a]).max() for a in angles) > 0.01
    assert res["objective.value"][-1] == pytest.approx(cli["objective.value"][-1], rel=1e-6)


@pytest.mark.parametrize("fmi3", [False, True])
def test_a_rods_fmus_model_exchange_refuses_another_counts_token(fmu_path, fmu3_path, tmp_path, capfd, fmi3):
    """A copy of the library that serves the 8-rod FMU (its Model Exchange instance made with
    that archive's token) refuses a Model Exchange instance of the six-rod token: no instance,
    one message naming both counts, and the first instance still runs."""
    from fmpy.fmi2 import FMU2Model
    from fmpy.fmi3 import FMU3Model

    fmu = rods_fmu(fmu_path, 8, fmi3)
    md = read_model_description(fmu)
    six = read_model_description(fmu3_path if fmi3 else fmu_path)
    with zipfile.ZipFile(fmu) as z:
        z.extractall(tmp_path)
    token, other = (md.instantiationToken, six.instantiationToken) if fmi3 else (md.guid, six.guid)
    kind = FMU3Model if fmi3 else FMU2Model
    make = lambda guid, name: kind(guid=guid, unzipDirectory=str(tmp_path), modelIdentifier="PelvicAssist",
                                   instanceName=name)
    first = make(token, "eight")
    first.instantiate()
    second = make(other, "six")
    with pytest.raises(Exception, match="instantiate"):
        second.instantiate()
    printed = capfd.readouterr().out
    lines = [l for l in printed.splitlines() if "already serves" in l]
    assert len(lines) == 1 and "the FMU of 8 rods" in lines[0] and "6 rods" in lines[0], printed
    assert "panic" not in printed.lower(), printed
    # The first instance is unharmed: it initializes and gives its derivatives.
    vr = {v.name: v.valueReference for v in md.modelVariables}
    if fmi3:
        first.enterInitializationMode(startTime=0.0)
        first.exitInitializationMode()
        assert np.isfinite(first.getFloat64([vr["pelvis.psi"]])[0])
    else:
        first.setupExperiment(startTime=0.0)
        first.enterInitializationMode()
        first.exitInitializationMode()
        assert np.isfinite(first.getReal([vr["pelvis.psi"]])[0])
    first.terminate()
    first.freeInstance()


@pytest.mark.parametrize("n", COUNTS)
def test_rods_fmus_carry_the_six_rod_fmus_binaries(fmu_path, fmu3_path, n):
    """Each platform's library in the n-rod archives (FMI 2.0 and 3.0) is the six-rod archive's,
    byte for byte: the six-rod FMUs' runs of every binary where it runs (test_platforms.py,
    test_fmi3_platforms.py: Co-Simulation and Model Exchange natively, under Wine and under
    qemu) are runs of these binaries too; what differs per count, the table the token selects,
    is run on the emulated platforms by crates/fmu/tests/fmu_rods.rs (scripts/test-all.sh)."""
    for six, rods in ((fmu_path, rods_fmu(fmu_path, n)), (fmu3_path, rods_fmu(fmu_path, n, fmi3=True))):
        with zipfile.ZipFile(six) as a, zipfile.ZipFile(rods) as b:
            bins = sorted(x for x in a.namelist() if x.startswith("binaries/"))
            assert bins == sorted(x for x in b.namelist() if x.startswith("binaries/")), rods
            assert len(bins) >= 1
            for x in bins:
                assert a.read(x) == b.read(x), f"{rods}: {x}"
