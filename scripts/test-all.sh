#!/usr/bin/env bash
# Runs every test of pelvic-assist from scratch on a fresh machine:
#   1. Rust: format and lint checks, the release build, `cargo test`;
#   2. the multi-platform FMU (scripts/cross-build.sh: installs the cross tools if missing,
#      builds linux64 for glibc >= 2.17, win64 and aarch64-linux, packages one FMU);
#      then the FMU's Rust C-ABI tests (fmu_abi, fmu_strict) on aarch64 under qemu and on win64
#      under Wine, and a second Rust host (the fmi crate) over 10 cycles of the FMI 2.0 and the
#      FMI 3.0 FMU;
#   3. Python: a venv with fmpy, pytest, fmutool and opensim (python_tests/requirements.txt), then pytest
#      against that FMU and the command line, including each binary run where it runs (the C
#      host natively, under Wine and under qemu-aarch64: python_tests/test_platforms.py).
# Usage: bash scripts/test-all.sh   (from anywhere; CARGO_TARGET_DIR is honoured)
set -euo pipefail
cd "$(dirname "$0")/.."
export CARGO_TERM_COLOR=never
TARGET_DIR="${CARGO_TARGET_DIR:-$PWD/target}"

step() { printf '\n== %s ==\n' "$*"; }

step "toolchain"
command -v cargo >/dev/null || { echo "cargo not found: install Rust (rustup)"; exit 1; }
# rust-toolchain.toml pins one compiler. Where rustup lacks that name but this machine's stable
# is that very version (a machine without access to rustup's servers), name it so: a link, as
# rustup's own toolchain folders are, and nothing is downloaded.
pinned=$(sed -n 's/^channel = "\(.*\)"$/\1/p' rust-toolchain.toml)
if command -v rustup >/dev/null && ! rustup toolchain list | grep -q "^$pinned-"; then
  if rustc +stable --version 2>/dev/null | grep -q "^rustc $pinned "; then
    host=$(rustc +stable -vV | sed -n 's/^host: //p')
    ln -s "$(rustc +stable --print sysroot)" "${RUSTUP_HOME:-$HOME/.rustup}/toolchains/$pinned-$host"
    echo "toolchain: $pinned is this machine's stable; linked as $pinned-$host"
  fi
fi
cargo --version
PY=${PYTHON:-python3}
if ! "$PY" -c 'import venv, ensurepip' 2>/dev/null; then
  # Debian's python3 splits venv/ensurepip into python3-venv.
  if command -v apt-get >/dev/null; then
    apt-get update -qq && apt-get install -y -qq python3-venv
  fi
fi

step "format and lint"
cargo fmt --all -- --check
cargo clippy --release --workspace --all-targets --locked -- -D warnings
cargo fmt --manifest-path tools/fmi_crate_host/Cargo.toml -- --check

step "build (release): every crate, the FMU's cdylib, the command line"
cargo build --release --locked --workspace

step "Rust tests"
cargo test --release --locked --workspace

VENV=${VENV:-$PWD/.venv}
export VENV

step "the multi-platform FMU: linux64 (glibc >= 2.17), win64, aarch64-linux"
bash scripts/cross-build.sh

step "the FMU's Rust C-ABI tests on aarch64-linux under qemu-aarch64 (user mode, no binfmt)"
# Built like the cross library (cargo-zigbuild, so the dependencies are shared) and run by
# qemu as cargo's runner; the tests load binaries/aarch64-linux of the multi-platform FMU.
# Without binfmt a test cannot spawn itself or the command line, so only the FMU tests run.
PATH="$VENV/bin:$HOME/.cargo/bin:$PATH" \
  CARGO_TARGET_AARCH64_UNKNOWN_LINUX_GNU_RUNNER="qemu-aarch64 -L /usr/aarch64-linux-gnu" \
  PELVIC_FMU="$TARGET_DIR/fmu/PelvicAssist.fmu" \
  cargo-zigbuild test --release --locked --target aarch64-unknown-linux-gnu.2.17 \
  -p pelvic-fmu --test fmu_abi --test fmu_strict
# The 1-rod FMU of cross-build.sh (the same binary, its description) likewise (fmu_rods).
PATH="$VENV/bin:$HOME/.cargo/bin:$PATH" \
  CARGO_TARGET_AARCH64_UNKNOWN_LINUX_GNU_RUNNER="qemu-aarch64 -L /usr/aarch64-linux-gnu" \
  PELVIC_FMU="$TARGET_DIR/fmu/PelvicAssist.fmu" PELVIC_FMU_RODS1="$TARGET_DIR/fmu/PelvicAssist-rods1.fmu" \
  cargo-zigbuild test --release --locked --target aarch64-unknown-linux-gnu.2.17 -p pelvic-fmu --test fmu_rods

step "the FMU's Rust C-ABI tests on win64 under Wine"
# cargo's runner is scripts/wine-runner.sh (Wine with the test-only ProcessPrng stand-in);
# the tests load binaries/win64 of the multi-platform FMU.
CARGO_TARGET_X86_64_PC_WINDOWS_GNU_LINKER=x86_64-w64-mingw32-gcc \
  CARGO_TARGET_X86_64_PC_WINDOWS_GNU_RUNNER="$PWD/scripts/wine-runner.sh" \
  PELVIC_FMU="$TARGET_DIR/fmu/PelvicAssist.fmu" \
  cargo test --release --locked --target x86_64-pc-windows-gnu \
  -p pelvic-fmu --test fmu_abi --test fmu_strict
# The 8-rod FMU of cross-build.sh (the same binary, its description) likewise (fmu_rods).
CARGO_TARGET_X86_64_PC_WINDOWS_GNU_LINKER=x86_64-w64-mingw32-gcc \
  CARGO_TARGET_X86_64_PC_WINDOWS_GNU_RUNNER="$PWD/scripts/wine-runner.sh" \
  PELVIC_FMU="$TARGET_DIR/fmu/PelvicAssist.fmu" PELVIC_FMU_RODS8="$TARGET_DIR/fmu/PelvicAssist-rods8.fmu" \
  cargo test --release --locked --target x86_64-pc-windows-gnu -p pelvic-fmu --test fmu_rods

step "a second Rust host: the fmi crate (crates.io) runs both FMUs' Co-Simulation over 10 cycles, OK only"
# (bindgen in fmi-sys needs libclang at build time: scripts/cross-build.sh installs it.)
cargo clippy --release --locked --quiet --manifest-path tools/fmi_crate_host/Cargo.toml -- -D warnings
cargo run --release --locked --quiet --manifest-path tools/fmi_crate_host/Cargo.toml -- \
  "$TARGET_DIR/fmu/PelvicAssist.fmu" 10
cargo run --release --locked --quiet --manifest-path tools/fmi_crate_host/Cargo.toml -- \
  "$TARGET_DIR/fmu/PelvicAssist-fmi3.fmu" 10 --fmi3

step "the application as \`cargo run --release\` builds it"
# Last of the host builds: cross-build.sh's `cargo run -p fmu_build` resolves the shared
# dependencies' features for fmu_build alone, which rebuilds the pelvis cdylib and the command
# line in place; building the application alone here leaves the artifacts the README's
# `cargo run --release -- …` wants, so the first command after this script compiles nothing.
cargo build --release --locked

step "Python venv (fmpy, pytest, fmutool, opensim)"
[ -x "$VENV/bin/python" ] || "$PY" -m venv "$VENV"
"$VENV/bin/python" -m pip install -q --upgrade pip
"$VENV/bin/python" -m pip install -q -r python_tests/requirements.txt

step "Python tests"
export PELVIC_FMU="$TARGET_DIR/fmu/PelvicAssist.fmu"
export PELVIC_CLI="$TARGET_DIR/release/pelvic-assist"
export PELVIC_CONTROLLER_FMU="$TARGET_DIR/fmu/HipController.fmu"
export PELVIC_FMU3="$TARGET_DIR/fmu/PelvicAssist-fmi3.fmu"
export PELVIC_CONTROLLER_FMU3="$TARGET_DIR/fmu/HipController-fmi3.fmu"
export PELVIC_SSP="$TARGET_DIR/fmu/PelvicAssistHipControl.ssp"
"$VENV/bin/python" -m pytest -q python_tests
