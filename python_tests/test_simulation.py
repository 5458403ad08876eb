"""fmpy.simulate_fmu against the command line `pelvic-assist simulate` on the same grid."""

import json
import subprocess
import zipfile

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import STEP, STRIDE

# JSON keys of a design rod -> FMU variable names (the key is the name plus its unit).
ROD_KEYS = {
    "beta_rad": "beta",
    "x_o_m": "x_o",
    "y_o_m": "y_o",
    "z_o_m": "z_o",
    "k_n_per_m": "k",
    "delta_m": "delta",
    "m_kg": "m",
    "d_m_m": "d_m",
    "d_s_m": "d_s",
}

# The CLI's CSV names its columns as the FMU names its outputs (one name per quantity).
COLUMNS = [
    "pelvis.psi", "pelvis.theta", "pelvis.phi", "reference.psi", "reference.theta", "reference.phi",
    "pelvis.psi_dot", "pelvis.theta_dot", "pelvis.phi_dot", "stance.side", "objective.value",
    "hip.torque_patient_x", "hip.torque_patient_y", "hip.torque_needed_z", "device.moment_y",
    "device.rod[1].length", "device.rod[4].tension", "hip.force_z", "stance.ground_reaction_z",
    "stance.knee", "stance.reach_ratio",
]


def run_cli(cli, tmp_path, design, ability, support, cycles):
    out = tmp_path / "cli.csv"
    cmd = [cli, "simulate", "--design", design, "--ability", str(ability), "--cycles", str(cycles), "--out", str(out)]
    if support is not None:
        cmd += ["--support", str(support)]
    subprocess.run(cmd, check=True, capture_output=True, text=True)
    with open(out) as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(out, delimiter=",", skiprows=1, ndmin=2)
    return {name: data[:, k] for k, name in enumerate(header)}


def compare(cli_rows, fmu_rows):
    assert len(cli_rows["time"]) == len(fmu_rows)
    np.testing.assert_allclose(fmu_rows["time"], cli_rows["time"], rtol=0, atol=1e-12)
    for name in COLUMNS:
        # The ground reaction differentiates the stance-leg positions twice over ±0.1 ms
        # (1/ε² = 1e8): the 1e-16 round-off of the two time grids shows at 1e-7 relative.
        tol = 1e-5 if "ground_reaction" in name else 1e-9
        np.testing.assert_allclose(fmu_rows[name], cli_rows[name], rtol=tol, atol=tol, err_msg=name)


def test_default_run_is_the_table2_case(fmu_path, cli_path, tmp_path):
    """No start values set: the paper's Table 2 case, as `simulate --design table2`."""
    cycles = 3
    cli = run_cli(cli_path, tmp_path, "table2", 0.0, None, cycles)
    res = simulate_fmu(fmu_path, stop_time=cycles * STRIDE, output_interval=STEP, output=COLUMNS)
    compare(cli, res)


def test_design_start_values_agree_with_the_cli(fmu_path, cli_path, tmp_path):
    """A changed design given as FMU start values and as a design JSON file for the CLI."""
    with zipfile.ZipFile(fmu_path) as z:
        design = json.loads(z.read("resources/design_table2.json"))
    design["rods"][0]["k_n_per_m"] = 90.0
    design["rods"][2]["delta_m"] = 0.2
    design["rods"][4]["z_o_m"] = 0.3
    design["rods"][5]["m_kg"] = 0.8
    path = tmp_path / "design.json"
    path.write_text(json.dumps(design))
    start = {}
    for i, rod in enumerate(design["rods"]):
        for key, name in ROD_KEYS.items():
            start[f"device.rod[{i + 1}].{name}"] = rod[key]
    start["device.f_g"] = 650.0  # the CLI gets it as --support
    start["subject.ability"] = 0.3
    cycles = 4
    cli = run_cli(cli_path, tmp_path, str(path), 0.3, 650.0, cycles)
    res = simulate_fmu(fmu_path, stop_time=cycles * STRIDE, output_interval=STEP, start_values=start,
                       output=COLUMNS)
    compare(cli, res)
    # and it is a different run from the default one
    default = simulate_fmu(fmu_path, stop_time=cycles * STRIDE, output_interval=STEP, output=["pelvis.phi"])
    assert np.abs(default["pelvis.phi"] - res["pelvis.phi"]).max() > 1e-3


def test_divergence_ends_the_run_cleanly(fmu_path, capfd):
    """No device, no ability: the pelvis falls; fmpy stops at the last good time, no NaN, and
    its logger (through fmpy's printf proxy: the FMU passes "%s" + the text) names the cause."""
    res = simulate_fmu(fmu_path, stop_time=2 * STRIDE, output_interval=0.001, start_values={"device.preset": 1},
                       output=["pelvis.psi", "pelvis.theta", "pelvis.phi", "hip.force_z"])
    assert res["time"][-1] < 0.5
    for name in res.dtype.names:
        assert np.all(np.isfinite(res[name]))
    assert np.abs(np.degrees(res["pelvis.psi"])).max() <= 60.0
    out = capfd.readouterr().out
    assert "[DISCARD] fmi2DoStep: simulation diverged at t = " in out, out
    assert "beyond the limit ±60.0°" in out


def test_fixed_parameter_after_initialization_is_refused(fmu_path, unzipped, model_description, vr):
    from fmpy.fmi1 import FMICallException
    from fmpy.fmi2 import FMU2Slave

    s = FMU2Slave(guid=model_description.guid, unzipDirectory=unzipped, modelIdentifier="PelvicAssist",
                  instanceName="fixed")
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    with pytest.raises(FMICallException):
        s.setReal([vr["subject.mass"]], [80.0])
    s.reset()
    s.freeInstance()


def test_study_designs_run_in_the_fmu_from_their_start_values_file(fmu_path, cli_path, tmp_path):
    """The study writes, per case, a design JSON for the CLI and an FMU start-values file for
    fmpy; both run the same case."""
    out = tmp_path / "study"
    subprocess.run([cli_path, "study", "--budget", "0.0002", "--monte-carlo", "2", "--quiet", "--out", str(out)],
                   check=True, capture_output=True, text=True)
    start = json.loads((out / "ability60_free.fmu_start_values.json").read_text())
    assert start["subject.ability"] == 0.6
    cycles = 2
    cli = run_cli(cli_path, tmp_path, str(out / "ability60_free.design.json"), 0.6, None, cycles)
    res = simulate_fmu(fmu_path, stop_time=cycles * STRIDE, output_interval=STEP, start_values=start,
                       output=COLUMNS)
    compare(cli, res)
