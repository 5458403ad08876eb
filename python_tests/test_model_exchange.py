"""FMI 2.0 Model Exchange of PelvicAssist.fmu through fmpy's own integrator (CVode, BDF with
root finding), against the FMU's Co-Simulation (its fixed-step RK4) over 10 gait cycles.

Both must be converged for the comparison to mean anything: the Table 2 orbit is unstable, so
it amplifies any truncation error. CVode runs at rtol 1e-10 and CS at solver.max_step = 1e-4 s
(RK4's error is then ~1e-12 rad per cycle); they must then agree to 1e-6 rad at every output
point. A damped stable optimum of the b5a582c study snapshot
(crates/core/tests/data/study-b5a582c) is checked the same way. The time events (the
stance switches) and a divergence (an event indicator ending the run) are checked too."""

import json
import re

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu

from conftest import ROOT, STRIDE
from test_simulation import ROD_KEYS

CYCLES = 10
ANGLES = ["pelvis.psi", "pelvis.theta", "pelvis.phi"]
GRID = STRIDE / 200  # s, the output grid (the default RK4 step)
DAMPED = ROOT / "crates" / "core" / "tests" / "data" / "study-b5a582c" / "ability30_free_stable_dampers.design.json"


def design_start_values(path):
    design = json.loads(path.read_text())
    start = {f"device.rod[{i + 1}].{name}": rod[key] for i, rod in enumerate(design["rods"]) for key, name in ROD_KEYS.items()}
    start.update({f"device.rod[{i + 1}].c": rod["c_n_s_per_m"] for i, rod in enumerate(design["rods"]) if "c_n_s_per_m" in rod})
    start["device.f_g"] = design["f_g_N"]
    start["subject.ability"] = int(re.match(r"ability(\d+)", path.name).group(1)) / 100
    return start


def on_grid(res):
    """The rows at the output grid (fmpy also records each event's time twice)."""
    t = res["time"]
    k = np.round(t / GRID)
    keep = np.isclose(t, k * GRID, rtol=0, atol=1e-9)
    _, first = np.unique(k[keep], return_index=True)
    return res[keep][first]


def test_the_model_description_offers_model_exchange(fmu_path):
    md = read_model_description(fmu_path, validate=True)
    assert md.modelExchange is not None and md.coSimulation is not None
    assert md.modelExchange.modelIdentifier == md.coSimulation.modelIdentifier == "PelvicAssist"
    assert md.numberOfContinuousStates == 7
    states = [d.variable.derivative.name for d in md.derivatives]
    assert states == ANGLES + [a + "_dot" for a in ANGLES] + ["objective.value"]
    assert [d.variable.name for d in md.derivatives] == [a + "_dot" for a in ANGLES] + [a + "_ddot" for a in ANGLES] + ["objective.rate"]
    # One event indicator per angle (the divergence limit) and per rod (the 1 mm collapse).
    assert md.numberOfEventIndicators == 3 + 6


@pytest.mark.parametrize("case", ["table2", "damped"])
def test_cvode_on_model_exchange_agrees_with_co_simulation(fmu_path, case):
    start = {} if case == "table2" else design_start_values(DAMPED)
    me = simulate_fmu(fmu_path, fmi_type="ModelExchange", stop_time=CYCLES * STRIDE, relative_tolerance=1e-10,
                      output_interval=GRID, start_values=start, output=ANGLES + ["objective.value"])
    cs = simulate_fmu(fmu_path, fmi_type="CoSimulation", stop_time=CYCLES * STRIDE, output_interval=GRID,
                      start_values={**start, "solver.max_step": 1e-4}, output=ANGLES + ["objective.value"])
    me, cs = on_grid(me), on_grid(cs)
    assert len(me) == len(cs) == round(CYCLES * STRIDE / GRID) + 1
    assert np.array_equal(np.round(me["time"] / GRID), np.round(cs["time"] / GRID))
    worst = max(np.abs(me[a] - cs[a]).max() for a in ANGLES)
    print(f"{case}: CVode (rtol 1e-10) on ME vs CS (max_step 1e-4 s) over {CYCLES} cycles: {worst:.3e} rad")
    assert worst <= 1e-6
    # The run moved (the comparison is not of two constants) and the objective is the same
    # integral in both.
    assert max(np.abs(cs[a]).max() for a in ANGLES) > 0.01
    assert me["objective.value"][-1] == pytest.approx(cs["objective.value"][-1], rel=1e-5)


def test_the_stance_switches_are_time_events(fmu_path):
    """fmpy records every event's time: the switches at k·T/2, nothing else (no state event on
    Table 2's lasting run)."""
    res = simulate_fmu(fmu_path, fmi_type="ModelExchange", stop_time=2 * STRIDE, output_interval=0.01, record_events=True,
                       output=["stance.side"])
    t = res["time"]
    twice = np.unique(t[1:][np.diff(t) == 0])
    # The switches in (0, stop], the last one at the stop time itself.
    assert np.allclose(twice, [0.5 * STRIDE, STRIDE, 1.5 * STRIDE, 2 * STRIDE], rtol=0, atol=1e-12), twice
    after = [res["stance.side"][np.flatnonzero(t == s)[-1]] for s in twice]
    assert after == [2, 1, 2, 1]


def test_a_divergence_ends_the_run_with_terminate_simulation(fmu_path, capfd):
    """No device and no ability: the pelvis falls over; the divergence indicator crosses zero,
    CVode locates it, the event update ends the run and says why (fmpy's own logger prints
    the message: a Python logger callback would outlive its run inside fmpy's logging
    library and crash the next simulation of the process)."""
    res = simulate_fmu(fmu_path, fmi_type="ModelExchange", stop_time=CYCLES * STRIDE, start_values={"device.preset": 1},
                       output=ANGLES)
    end = res["time"][-1]
    assert end < CYCLES * STRIDE
    limit = np.radians(60)
    worst = max(np.abs(res[a][-1]) for a in ANGLES)
    assert worst == pytest.approx(limit, abs=1e-6), (end, worst)
    printed = capfd.readouterr().out
    assert "terminateSimulation" in printed and "limit" in printed, printed[-500:]
