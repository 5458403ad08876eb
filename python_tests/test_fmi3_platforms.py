"""The multi-platform FMI 3.0 FMU (PelvicAssist-fmi3.fmu, Model Exchange and Co-Simulation): its
three binaries in the FMI 3.0 platform folders, each run where it runs by the FMI 3.0 C host
(tests/c_host/fmi3_host.c, built against third_party/fmi3/headers) for its platform:
x86_64-linux natively, x86_64-windows under Wine (scripts/wine-runner.sh, with the test-only
ProcessPrng stand-in), aarch64-linux under qemu-aarch64 (user mode, with the Debian cross libc as
its root). The Co-Simulation and the Model Exchange angles must agree bit for bit in time and to
1e-12 rad across the platforms. Every tool must be present: a missing one fails the test, it
never skips. The tools and the helpers are those of test_platforms.py (the FMI 2.0 FMU)."""

import re
import subprocess
import xml.etree.ElementTree as ET
import zipfile

import numpy as np
import pytest

from conftest import ROOT, _target_dir
from test_platforms import AARCH64_ROOT, tool, winpath

HOST_C = ROOT / "tests" / "c_host" / "fmi3_host.c"
HEADERS = ROOT / "third_party" / "fmi3" / "headers"
# Runs a Windows executable under Wine with the test-only ProcessPrng stand-in
# (tests/c_host/process_prng.c, test_platforms.PRNG_C) built next to it, in the same prefix.
WINE_RUNNER = ROOT / "scripts" / "wine-runner.sh"
PLATFORMS = ["x86_64-linux", "x86_64-windows", "aarch64-linux"]
STEPS, H = 2000, 1e-3
NAMES = ["pelvis.psi", "pelvis.theta", "pelvis.phi", "input.hip_torque_y"]


@pytest.fixture(scope="module")
def unpacked3(fmu3_path, tmp_path_factory):
    d = tmp_path_factory.mktemp("fmi3")
    with zipfile.ZipFile(fmu3_path) as z:
        z.extractall(d)
    return d


@pytest.fixture(scope="module")
def description3(unpacked3):
    """What the host needs from modelDescription.xml: the token, value references by name,
    the default stride time (s) and the ME state and event-indicator counts."""
    root = ET.parse(unpacked3 / "modelDescription.xml").getroot()
    assert root.get("fmiVersion") == "3.0", root.get("fmiVersion")
    variables = {v.get("name"): v for v in root.find("ModelVariables")}
    structure = root.find("ModelStructure")
    return {
        "root": root,
        "token": root.get("instantiationToken"),
        "vr": {n: variables[n].get("valueReference") for n in NAMES if n in variables},
        "stride": float(variables["gait.stride_time"].get("start")) if "gait.stride_time" in variables else None,
        "states": len(structure.findall("ContinuousStateDerivative")),
        "indicators": len(structure.findall("EventIndicator")),
    }


def library(unpacked, platform):
    ext = "dll" if platform.endswith("-windows") else "so"
    p = unpacked / "binaries" / platform / f"PelvicAssist.{ext}"
    assert p.is_file(), f"{p.relative_to(unpacked)} missing: build the multi-platform FMI 3.0 FMU"
    return p


@pytest.mark.parametrize("platform", PLATFORMS)
def test_the_fmi3_archive_has_a_binary_per_platform(unpacked3, platform):
    library(unpacked3, platform)


def test_the_fmi3_description_has_both_interfaces_and_the_variables(description3):
    root = description3["root"]
    me, cs = root.find("ModelExchange"), root.find("CoSimulation")
    assert me is not None and cs is not None, "ModelExchange and CoSimulation both"
    assert me.get("modelIdentifier") == cs.get("modelIdentifier") == "PelvicAssist"
    assert description3["token"], "no instantiationToken"
    assert set(description3["vr"]) == set(NAMES), f"missing {set(NAMES) - set(description3['vr'])}"
    assert description3["stride"] and description3["stride"] > 0, "no gait.stride_time start value"
    # ψ, θ, φ, their rates and the running objective.
    assert description3["states"] == 7
    # FMU state get/set and serialization: the C host's Co-Simulation round trip relies on them.
    assert cs.get("canGetAndSetFMUState") == "true" and cs.get("canSerializeFMUState") == "true"


def compile_host(platform, out_dir):
    flags = ["-O1", "-ffp-contract=off", "-Wall", "-Werror", f"-I{HEADERS}"]
    if platform == "x86_64-linux":
        exe = out_dir / "fmi3_host"
        subprocess.run([tool("gcc"), *flags, "-o", str(exe), str(HOST_C), "-ldl"], check=True)
    elif platform == "aarch64-linux":
        exe = out_dir / "fmi3_host_aarch64"
        subprocess.run([tool("aarch64-linux-gnu-gcc"), *flags, "-o", str(exe), str(HOST_C), "-ldl"], check=True)
    else:
        exe = out_dir / "fmi3_host.exe"
        subprocess.run([tool("x86_64-w64-mingw32-gcc"), *flags, "-static", "-o", str(exe), str(HOST_C)], check=True)
    return exe


ME_LINE = re.compile(
    r"ME: (\d+) continuous states, (\d+) event indicators; (\d+) time events"
    r"(?: \(first at (\S+) s, every (\S+) s\))?, (\d+) state events, (\d+) step events")


def run_host(platform, unpacked, description, out_dir):
    exe = compile_host(platform, out_dir)
    lib = library(unpacked, platform)
    vrs = [description["vr"][n] for n in NAMES]
    out_cs, out_me = out_dir / f"cs-{platform}.txt", out_dir / f"me-{platform}.txt"
    resources = unpacked / "resources"
    # FMI 3.0: a native path, with the trailing separator.
    if platform == "x86_64-linux":
        cmd = [str(exe), str(lib), f"{resources}/", description["token"], str(out_cs), str(out_me), *vrs]
    elif platform == "aarch64-linux":
        cmd = [tool("qemu-aarch64"), "-L", AARCH64_ROOT, str(exe), str(lib), f"{resources}/", description["token"],
               str(out_cs), str(out_me), *vrs]
    else:
        tool("wine")
        # The runner's Wine prefix is <target>/wine-prefix: Wine creates it, not its parent.
        _target_dir().mkdir(parents=True, exist_ok=True)
        cmd = [tool("bash"), str(WINE_RUNNER), str(exe), winpath(lib), winpath(resources) + "\\",
               description["token"], winpath(out_cs), winpath(out_me), *vrs]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=900)
    assert r.returncode == 0 and "all checks passed" in r.stdout, f"{platform}:\n{r.stdout}\n{r.stderr}"
    # The illegal call and the wrong token were refused with messages (the host checks that
    # each logged an error), not crashes.
    assert "illegal call sequence" in r.stdout.lower(), r.stdout
    assert re.search(r"^\[token [34] ", r.stdout, re.M), r.stdout
    me = ME_LINE.search(r.stdout)
    assert me, r.stdout
    return {"cs": np.loadtxt(out_cs), "me": np.loadtxt(out_me), "stdout": r.stdout, "me_line": me}


@pytest.fixture(scope="module")
def hosts(unpacked3, description3, tmp_path_factory):
    """The host's run on a platform, done once per platform (a failure is kept and raised again)."""
    out_dir = tmp_path_factory.mktemp("fmi3-hosts")
    done = {}

    def run(platform):
        if platform not in done:
            try:
                done[platform] = run_host(platform, unpacked3, description3, out_dir)
            except AssertionError as e:
                done[platform] = e
        if isinstance(done[platform], AssertionError):
            raise done[platform]
        return done[platform]

    return run


@pytest.mark.parametrize("platform", PLATFORMS)
def test_the_fmi3_c_host_passes_and_handles_every_stance_switch(hosts, description3, platform):
    m = hosts(platform)["me_line"]
    nx, nz, time_events = int(m.group(1)), int(m.group(2)), int(m.group(3))
    assert nx == description3["states"] and nz == description3["indicators"], m.group(0)
    # The time events are the stance switches, every half stride from the start, as reported by
    # the FMU's nextEventTime: all of those in (0, 2] s, and no state event (the divergence
    # limit and the spring collapse end the run, which the host already refuses).
    half = description3["stride"] / 2
    assert m.group(4) is not None, f"no time event reported: {m.group(0)}"
    first, period = float(m.group(4)), float(m.group(5))
    assert abs(first - half) <= 1e-12 and abs(period - half) <= 1e-12, m.group(0)
    assert time_events == sum(1 for k in range(1, 100) if k * half <= STEPS * H + 1e-12), m.group(0)
    assert int(m.group(6)) == 0, m.group(0)


@pytest.mark.parametrize("interface", ["cs", "me"])
@pytest.mark.parametrize("platform", ["x86_64-windows", "aarch64-linux"])
def test_the_fmi3_c_host_gets_the_same_angles_on_every_platform(hosts, platform, interface):
    ref, got = hosts("x86_64-linux")[interface], hosts(platform)[interface]
    assert ref.shape == got.shape == (STEPS, 4)
    assert np.array_equal(ref[:, 0], got[:, 0])
    diff = np.abs(got[:, 1:] - ref[:, 1:]).max()
    print(f"{interface.upper()} {platform} vs x86_64-linux: largest angle difference over 2 s of 1 ms steps "
          f"{diff:.3e} rad")
    assert diff <= 1e-12
    # The torque input moved the pelvis away from the reference run's: the run is not trivial.
    assert np.abs(ref[:, 1:]).max() > 0.05


def test_model_exchange_and_co_simulation_agree(hosts):
    """The host's 1 ms RK4 of the ME derivatives against the FMU's own CS integration: the same
    ODE, so the same angles up to the two integrators and the torque held over each CS step."""
    run = hosts("x86_64-linux")
    diff = np.abs(run["me"][:, 1:] - run["cs"][:, 1:]).max()
    print(f"largest ME-CS angle difference over 2 s: {diff:.3e} rad")
    assert diff <= 1e-2
