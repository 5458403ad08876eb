"""The FMU on a measured trial's gait: `pelvic-assist gait` writes the start values of the
OpenSim trial in data/raw/opensim/, and simulate_fmu with them agrees with `simulate --gait`."""

import json
import subprocess

import numpy as np
from fmpy import simulate_fmu

from conftest import ROOT
from test_simulation import COLUMNS, compare

IK = str(ROOT / "data/raw/opensim/subject01_walk1_ik.mot")
GRF = str(ROOT / "data/raw/opensim/subject01_walk1_grf.mot")


def test_the_fmu_on_the_trials_start_values_agrees_with_the_command_line(fmu_path, cli_path, tmp_path):
    gait = tmp_path / "gait.json"
    subprocess.run([cli_path, "gait", IK, "--grf", GRF, "--mass", "75", "--out", str(gait)],
                   check=True, capture_output=True, text=True)
    start = json.loads(gait.read_text())["fmu_start_values"]
    stride = start["gait.stride_time"]
    assert abs(stride - 1.234) < 0.001
    assert start["subject.mass"] == 75.0
    start["subject.ability"] = 1.0
    start["device.preset"] = 1
    csv = tmp_path / "cli.csv"
    subprocess.run([cli_path, "simulate", "--gait", IK, "--grf", GRF, "--mass", "75", "--design", "none",
                    "--ability", "1", "--out", str(csv)], check=True, capture_output=True, text=True)
    with open(csv) as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(csv, delimiter=",", skiprows=1, ndmin=2)
    cli = {name: data[:, k] for k, name in enumerate(header)}
    # The CLI records every RK4 step: the FMU communicates on the same grid.
    steps = len(cli["time"]) - 1
    res = simulate_fmu(fmu_path, stop_time=stride, output_interval=stride / steps, start_values=start,
                       output=COLUMNS)
    compare(cli, res)
    # The trial's reference, not the default one: the desired rotation differs.
    default = simulate_fmu(fmu_path, stop_time=stride, output_interval=stride / steps,
                           start_values={"device.preset": 1, "subject.ability": 1.0,
                                         "gait.stride_time": stride, "subject.mass": 75.0},
                           output=["reference.psi"])
    assert np.abs(default["reference.psi"] - res["reference.psi"]).max() > 0.01
