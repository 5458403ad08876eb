"""The multi-platform PelvicAssist.fmu (scripts/cross-build.sh): each binary checked for what it
needs from the system, and run where it runs by a small C host (tests/c_host/fmu_host.c) built
for its platform: linux64 natively, win64 under Wine, aarch64-linux under qemu-aarch64 (user
mode, with the Debian cross libc as its root: binfmt is not needed). Every tool must be
present: a missing one fails the test, it never skips."""

import os
import re
import shutil
import subprocess
import zipfile
from pathlib import Path

import fmpy
import numpy as np
import pytest

from conftest import ROOT, _target_dir

HOST_C = ROOT / "tests" / "c_host" / "fmu_host.c"
PRNG_C = ROOT / "tests" / "c_host" / "process_prng.c"
PRNG_DEF = ROOT / "tests" / "c_host" / "process_prng.def"
HEADERS = Path(fmpy.__file__).parent / "c-code"
AARCH64_ROOT = "/usr/aarch64-linux-gnu"
# What a Windows DLL may import: the system's own DLLs (no MinGW runtime such as
# libgcc_s_seh-1.dll or libwinpthread-1.dll, no MSVC runtime to install).
WINDOWS_SYSTEM_DLLS = {
    "kernel32.dll", "ntdll.dll", "msvcrt.dll", "userenv.dll", "ws2_32.dll", "advapi32.dll",
    "bcryptprimitives.dll", "bcrypt.dll", "api-ms-win-core-synch-l1-2-0.dll", "shell32.dll",
    "ole32.dll", "user32.dll", "secur32.dll",
}
PLATFORMS = ["linux64", "win64", "aarch64-linux"]


def tool(name):
    path = shutil.which(name)
    assert path, f"{name} not found: run scripts/cross-build.sh (it installs the cross tools)"
    return path


@pytest.fixture(scope="module")
def unpacked(fmu_path, tmp_path_factory):
    d = tmp_path_factory.mktemp("multi")
    with zipfile.ZipFile(fmu_path) as z:
        z.extractall(d)
    return d


def library(unpacked, platform):
    ext = "dll" if platform.startswith("win") else "so"
    p = unpacked / "binaries" / platform / f"PelvicAssist.{ext}"
    assert p.is_file(), f"{p.relative_to(unpacked)} missing: build the FMU with scripts/cross-build.sh"
    return p


def glibc_versions(lib):
    out = subprocess.run([tool("objdump"), "-T", str(lib)], check=True, capture_output=True, text=True).stdout
    return sorted({tuple(int(x) for x in v.split(".")) for v in re.findall(r"GLIBC_(\d+(?:\.\d+)+)", out)})


@pytest.mark.parametrize("platform", ["linux64", "aarch64-linux"])
def test_linux_binaries_need_at_most_glibc_2_17(unpacked, platform):
    versions = glibc_versions(library(unpacked, platform))
    assert versions, "no GLIBC symbol versions at all: not a glibc binary?"
    assert max(versions) <= (2, 17), f"needs GLIBC_{'.'.join(map(str, max(versions)))}"


def test_the_windows_dll_imports_only_system_dlls(unpacked):
    out = subprocess.run([tool("x86_64-w64-mingw32-objdump"), "-p", str(library(unpacked, "win64"))],
                         check=True, capture_output=True, text=True).stdout
    imports = {m.lower() for m in re.findall(r"DLL Name: (\S+)", out)}
    assert "kernel32.dll" in imports
    assert imports <= WINDOWS_SYSTEM_DLLS, f"non-system DLLs: {sorted(imports - WINDOWS_SYSTEM_DLLS)}"


def test_the_archive_carries_the_licences(fmu_path):
    with zipfile.ZipFile(fmu_path) as z:
        names = set(z.namelist())
        entry = z.read("documentation/licenses/license.txt").decode()
        project = z.read("documentation/licenses/LICENSE-pelvic-assist.txt").decode()
    assert {f"binaries/{p}/PelvicAssist.{'dll' if p == 'win64' else 'so'}" for p in PLATFORMS} <= names
    assert "CC BY 4.0" in entry and "Fukuchi" in entry and "OpenSim" in entry and "Apache" in entry
    assert project.startswith("MIT License")


def compile_host(platform, out_dir):
    flags = ["-O1", "-ffp-contract=off", "-Wall", "-Werror", f"-I{HEADERS}"]
    if platform == "linux64":
        exe = out_dir / "fmu_host"
        subprocess.run([tool("gcc"), *flags, "-o", str(exe), str(HOST_C), "-ldl"], check=True)
    elif platform == "aarch64-linux":
        exe = out_dir / "fmu_host_aarch64"
        subprocess.run([tool("aarch64-linux-gnu-gcc"), *flags, "-o", str(exe), str(HOST_C), "-ldl"], check=True)
    else:
        exe = out_dir / "fmu_host.exe"
        gcc = tool("x86_64-w64-mingw32-gcc")
        subprocess.run([gcc, *flags, "-static", "-o", str(exe), str(HOST_C)], check=True)
        # Wine < 8.13 has no ProcessPrng, which Rust's std imports: the test-only stand-in
        # goes next to the host (the application folder comes first in the DLL search).
        subprocess.run([gcc, "-O1", "-Wall", "-shared", "-o", str(out_dir / "bcryptprimitives.dll"),
                        str(PRNG_C), str(PRNG_DEF), "-ladvapi32"], check=True)
    return exe


def winpath(p):
    return "Z:" + str(p).replace("/", "\\")


def run_host(platform, unpacked, out_dir):
    exe = compile_host(platform, out_dir)
    lib = library(unpacked, platform)
    xml = (unpacked / "modelDescription.xml").read_text()
    guid = re.search(r'guid="([^"]+)"', xml).group(1)
    vr = {n: re.search(rf'name="{re.escape(n)}"[^>]*valueReference="(\d+)"', xml).group(1)
          for n in ["pelvis.psi", "pelvis.theta", "pelvis.phi", "input.hip_torque_y"]}
    out = out_dir / f"angles-{platform}.txt"
    vrs = [vr["pelvis.psi"], vr["pelvis.theta"], vr["pelvis.phi"], vr["input.hip_torque_y"]]
    resources = (unpacked / "resources").as_uri()
    env = dict(os.environ)
    if platform == "linux64":
        cmd = [str(exe), str(lib), resources, guid, str(out), *vrs]
    elif platform == "aarch64-linux":
        cmd = [tool("qemu-aarch64"), "-L", AARCH64_ROOT, str(exe), str(lib), resources, guid, str(out), *vrs]
    else:
        env.update(WINEPREFIX=str(_target_dir() / "wine-prefix"), WINEDEBUG="-all",
                   WINEDLLOVERRIDES="bcryptprimitives=n")
        cmd = [tool("wine"), str(exe), winpath(lib), resources, guid, winpath(out), *vrs]
    r = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=600)
    assert r.returncode == 0 and "all checks passed" in r.stdout, f"{platform}:\n{r.stdout}\n{r.stderr}"
    # The illegal call and the wrong GUID were refused with messages, not crashes.
    assert "illegal call sequence" in r.stdout and "wrong GUID" in r.stdout, r.stdout
    return np.loadtxt(out)


@pytest.fixture(scope="module")
def runs(unpacked, tmp_path_factory):
    out_dir = tmp_path_factory.mktemp("hosts")
    return {p: run_host(p, unpacked, out_dir) for p in PLATFORMS}


@pytest.mark.parametrize("platform", ["win64", "aarch64-linux"])
def test_the_c_host_gets_the_same_angles_on_every_platform(runs, platform):
    ref, got = runs["linux64"], runs[platform]
    assert ref.shape == got.shape == (2000, 4)
    assert np.array_equal(ref[:, 0], got[:, 0])
    diff = np.abs(got[:, 1:] - ref[:, 1:]).max()
    print(f"{platform} vs linux64: largest angle difference over 2 s of 1 ms steps {diff:.3e} rad")
    assert diff <= 1e-12
    # The torque input moved the pelvis away from the reference run's: the run is not trivial.
    assert np.abs(ref[:, 1:]).max() > 0.05
