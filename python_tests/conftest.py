"""Fixtures of the PelvicAssist.fmu tests.

The FMU is $PELVIC_FMU or target/fmu/PelvicAssist.fmu, the portable FMU (build it with
`bash scripts/cross-build.sh`; `cargo run --release -p fmu_build` writes this machine's host-only
set into target/fmu/host/, usable with PELVIC_FMU=target/fmu/host/PelvicAssist.fmu and so on,
but test_platforms.py needs the portable one); the command line is $PELVIC_CLI or
target/release/pelvic-assist (`cargo build --release`). fmu_build also writes the controller
FMU ($PELVIC_CONTROLLER_FMU or target/fmu/HipController.fmu) and the SSP system of both
($PELVIC_SSP or target/fmu/PelvicAssistHipControl.ssp). The FMI 3.0 FMU (Model Exchange and
Co-Simulation, python_tests/test_fmi3_platforms.py) is $PELVIC_FMU3 or
target/fmu/PelvicAssist-fmi3.fmu.
"""

import os
import shutil
from pathlib import Path

import pytest
from fmpy import extract, read_model_description

ROOT = Path(__file__).resolve().parent.parent
STRIDE = 1.44  # s, the FMU's default gait.stride_time
STEP = 0.0072  # s, the default RK4 step and the CLI's output grid (T/200)


def _target_dir() -> Path:
    t = os.environ.get("CARGO_TARGET_DIR")
    return Path(t) if t else ROOT / "target"


@pytest.fixture(scope="session")
def fmu_path() -> str:
    p = Path(os.environ.get("PELVIC_FMU") or _target_dir() / "fmu" / "PelvicAssist.fmu")
    if not p.is_file():
        raise FileNotFoundError(f"{p} not found: build it with `bash scripts/cross-build.sh` (or set PELVIC_FMU, e.g. to target/fmu/host/PelvicAssist.fmu from `cargo run --release -p fmu_build`)")
    return str(p)


def _built(env: str, name: str) -> str:
    p = Path(os.environ.get(env) or _target_dir() / "fmu" / name)
    if not p.is_file():
        raise FileNotFoundError(f"{p} not found: build it with `bash scripts/cross-build.sh` (or set {env}, e.g. to target/fmu/host/{name} from `cargo run --release -p fmu_build`)")
    return str(p)


@pytest.fixture(scope="session")
def controller_fmu_path() -> str:
    return _built("PELVIC_CONTROLLER_FMU", "HipController.fmu")


@pytest.fixture(scope="session")
def ssp_path() -> str:
    return _built("PELVIC_SSP", "PelvicAssistHipControl.ssp")


@pytest.fixture(scope="session")
def fmu3_path() -> str:
    """The FMI 3.0 FMU (Model Exchange and Co-Simulation), like fmu_path for the FMI 2.0 one."""
    return _built("PELVIC_FMU3", "PelvicAssist-fmi3.fmu")


@pytest.fixture(scope="session")
def cli_path() -> str:
    p = Path(os.environ.get("PELVIC_CLI") or _target_dir() / "release" / "pelvic-assist")
    if not p.is_file():
        raise FileNotFoundError(f"{p} not found: build it with `cargo build --release` (or set PELVIC_CLI)")
    return str(p)


@pytest.fixture(scope="session")
def model_description(fmu_path):
    return read_model_description(fmu_path)


@pytest.fixture(scope="session")
def vr(model_description):
    """Value reference by variable name."""
    return {v.name: v.valueReference for v in model_description.modelVariables}


@pytest.fixture(scope="session")
def unzipped(fmu_path):
    d = extract(fmu_path)
    yield d
    shutil.rmtree(d, ignore_errors=True)
