"""A strict master's view through fmpy (fmusim stops on any status but fmi2OK): the default
experiment and every committed study optimum (docs/study/*.design.json) over 10 gait cycles in
1 ms steps. Every FMI call returns fmi2OK; a design that diverges ends with one fmi2DoStep
returning fmi2Discard, the last call of its run before fmi2Terminate/fmi2FreeInstance."""

import json
import re

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import ROOT, STRIDE
from test_simulation import ROD_KEYS

CYCLES = 10
# The snapshot's optima: paper and periodic objectives, and the stable objective without and
# with dampers (the damped job's extra seeds, `*_seed<N>.design.json`, are left to the Rust
# load test).
STUDY = sorted(
    p
    for p in (ROOT / "docs" / "study").glob("*.design.json")
    if "_seed" not in p.name and not p.name.endswith(".start.design.json")
)
assert len(STUDY) == 20, "the study's twenty optima"


def run(fmu_path, start_values):
    calls = []
    res = simulate_fmu(
        fmu_path,
        stop_time=CYCLES * STRIDE,
        step_size=1e-3,
        output_interval=1e-3,
        start_values=start_values,
        output=["stance.ground_reaction_x", "stance.ground_reaction_y", "stance.ground_reaction_z", "stance.reach_ratio"],
        fmi_call_logger=calls.append,
    )
    statuses = [(c.split("(")[0], m.group(1)) for c in calls if (m := re.search(r" -> ([A-Z]+)$", c))]
    return res, statuses


def check(statuses):
    """Only OK, except one final fmi2DoStep Discard; returns whether the run diverged."""
    bad = [(i, s) for i, s in enumerate(statuses) if s[1] != "OK"]
    if not bad:
        return False
    assert len(bad) == 1 and bad[0][1] == ("fmi2DoStep", "DISCARD"), bad[:5]
    after = [f for f, _ in statuses[bad[0][0] + 1 :]]
    assert set(after) <= {"fmi2Terminate", "fmi2FreeInstance", "fmi2GetReal", "fmi2GetRealStatus", "fmi2GetBooleanStatus"}, after
    return True


def test_the_default_experiment_runs_ten_cycles_with_only_ok(fmu_path):
    res, statuses = run(fmu_path, {})
    assert not check(statuses)
    assert sum(1 for f, _ in statuses if f == "fmi2DoStep") == round(CYCLES * STRIDE / 1e-3)
    assert res["time"][-1] == pytest.approx(CYCLES * STRIDE, abs=1e-9)
    # Table 2 takes the stance leg beyond reach: the message is logged, the status stays OK,
    # and the ground reaction stays physical (below 3 body weights of the 70 kg subject).
    assert res["stance.reach_ratio"].max() > 1.0
    grf = np.sqrt(sum(res[f"stance.ground_reaction_{a}"] ** 2 for a in "xyz"))
    assert grf.max() < 3 * 70 * 9.81


@pytest.mark.parametrize("path", STUDY, ids=[p.name.split(".")[0] for p in STUDY])
def test_every_study_optimum_returns_only_ok_until_it_ends(fmu_path, path):
    design = json.loads(path.read_text())
    start = {f"device.rod[{i + 1}].{name}": rod[key] for i, rod in enumerate(design["rods"]) for key, name in ROD_KEYS.items()}
    # A rod's damper (N·s/m), when the design has one.
    start.update({f"device.rod[{i + 1}].c": rod["c_n_s_per_m"] for i, rod in enumerate(design["rods"]) if "c_n_s_per_m" in rod})
    start["device.f_g"] = design["f_g_N"]
    start["subject.ability"] = int(re.match(r"ability(\d+)", path.name).group(1)) / 100
    res, statuses = run(fmu_path, start)
    diverged = check(statuses)
    lasted = res["time"][-1]
    assert diverged != (lasted == pytest.approx(CYCLES * STRIDE, abs=1e-9)), lasted
    grf = np.sqrt(sum(res[f"stance.ground_reaction_{a}"] ** 2 for a in "xyz"))
    assert grf.max() < 3 * 70 * 9.81

