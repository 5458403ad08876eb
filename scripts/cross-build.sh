#!/usr/bin/env bash
# Builds the shared library of PelvicAssist.fmu for every platform of the multi-platform FMUs
# and packages them (fmu_build --binary): the same three libraries (each exports the FMI 2.0
# and the FMI 3.0 functions) go into PelvicAssist.fmu (FMI 2.0 folders, below) and into
# PelvicAssist-fmi3.fmu (FMI 3.0 platform tuples: x86_64-linux, x86_64-windows, aarch64-linux);
# no second build.
#   binaries/linux64        x86_64 Linux, glibc >= 2.17 (cargo-zigbuild + ziglang, target
#                           x86_64-unknown-linux-gnu.2.17)
#   binaries/win64          x86_64 Windows DLL (x86_64-pc-windows-gnu, MinGW-w64 linker; only
#                           system DLLs imported)
#   binaries/aarch64-linux  64-bit ARM Linux, glibc >= 2.17 (cargo-zigbuild,
#                           aarch64-unknown-linux-gnu.2.17): FMI 2.0.5 names no folder for ARM
#                           and prescribes the FMI 3.0 platform tuple (docs/FMU.md)
# Each library is the cdylib built alone (`cargo rustc --crate-type cdylib`), without debug
# information or symbol table (the exported fmi2* and fmi3* functions stay). First installs what is
# missing, quietly and idempotently: Debian packages (MinGW-w64, the aarch64 cross compiler
# and libc, qemu-user, wine, libclang-dev), the rustup targets, ziglang (PyPI, into $VENV) and
# cargo-zigbuild (crates.io). A missing tool fails the script.
# Usage: bash scripts/cross-build.sh   (CARGO_TARGET_DIR and VENV are honoured)
set -euo pipefail
cd "$(dirname "$0")/.."
TARGET_DIR="${CARGO_TARGET_DIR:-$PWD/target}"
VENV=${VENV:-$PWD/.venv}
PY=${PYTHON:-python3}
ZIGBUILD_VERSION=0.25.0
started=$(date +%s)
elapsed() { echo "$(( $(date +%s) - started )) s"; }

# --- tools -----------------------------------------------------------------------------------
# (libclang-dev: for the second Rust host of scripts/test-all.sh, whose fmi-sys runs bindgen.)
APT_PACKAGES=(gcc-mingw-w64-x86-64 binutils-mingw-w64-x86-64 gcc-aarch64-linux-gnu
  libc6-dev-arm64-cross binutils-aarch64-linux-gnu qemu-user wine wine64 binutils libclang-dev)
missing=()
for p in "${APT_PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "cross-build: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
rustup target add x86_64-pc-windows-gnu aarch64-unknown-linux-gnu x86_64-unknown-linux-gnu \
  >/dev/null 2>&1 || { echo "cross-build: rustup target add failed" >&2; exit 1; }
[ -x "$VENV/bin/python" ] || "$PY" -m venv "$VENV"
"$VENV/bin/python" -c 'import ziglang' 2>/dev/null || {
  echo "cross-build: installing ziglang into $VENV (pip)"
  "$VENV/bin/python" -m pip install ziglang
}
# cargo-zigbuild finds zig through `python3 -m ziglang`: the venv's python first on PATH.
export PATH="$VENV/bin:$HOME/.cargo/bin:$PATH"
if [ "$(cargo-zigbuild --version 2>/dev/null)" != "cargo-zigbuild $ZIGBUILD_VERSION" ]; then
  echo "cross-build: installing cargo-zigbuild $ZIGBUILD_VERSION (cargo's output follows)"
  cargo install --locked cargo-zigbuild --version "$ZIGBUILD_VERSION"
fi
for tool in cargo-zigbuild x86_64-w64-mingw32-gcc x86_64-w64-mingw32-objdump \
  aarch64-linux-gnu-gcc qemu-aarch64 wine objdump; do
  command -v "$tool" >/dev/null || { echo "cross-build: $tool not found" >&2; exit 1; }
done
echo "cross-build: tools ready ($(elapsed))"

# --- the three libraries ---------------------------------------------------------------------
export CARGO_TARGET_X86_64_PC_WINDOWS_GNU_LINKER=x86_64-w64-mingw32-gcc
build() { # build TOOL TRIPLE
  echo "cross-build: building $2 (cargo's output follows)"
  "$1" rustc --release --locked -p pelvic-fmu --lib --crate-type cdylib --target "$2" \
    -- -C strip=symbols
  echo "cross-build: $2 ($(elapsed))"
}
build cargo-zigbuild x86_64-unknown-linux-gnu.2.17
build cargo x86_64-pc-windows-gnu
build cargo-zigbuild aarch64-unknown-linux-gnu.2.17

linux64="$TARGET_DIR/x86_64-unknown-linux-gnu/release/libpelvic_fmu.so"
win64="$TARGET_DIR/x86_64-pc-windows-gnu/release/pelvic_fmu.dll"
aarch64="$TARGET_DIR/aarch64-unknown-linux-gnu/release/libpelvic_fmu.so"
cargo run --release --locked -p fmu_build -- \
  --binary "linux64=$linux64" --binary "win64=$win64" --binary "aarch64-linux=$aarch64"
# The FMUs of 1 and 8 rods from the same libraries (python_tests/test_rods.py): only their
# modelDescription.xml differs (docs/FMU.md, "Other rod counts").
for n in 1 8; do
  cargo run --release --locked -p fmu_build -- --rods "$n" \
    --binary "linux64=$linux64" --binary "win64=$win64" --binary "aarch64-linux=$aarch64"
done
# The sizes, with the commit and compiler they were built with (the README points here).
sizes="$TARGET_DIR/fmu/binary-sizes.txt"
{
  echo "# scripts/cross-build.sh at $(git rev-parse --short HEAD 2>/dev/null || echo unknown), $(rustc --version), $(uname -m), $(date -u +%Y-%m-%d)"
  for f in "$linux64" "$win64" "$aarch64"; do
    printf '%9d bytes  %s\n' "$(stat -c %s "$f")" "${f#"$TARGET_DIR"/}"
  done
} > "$sizes.tmp" && mv "$sizes.tmp" "$sizes"
sed 's/^/cross-build: /' "$sizes"
# Both archives carry the three libraries, each in its version's folder.
"$VENV/bin/python" - "$TARGET_DIR/fmu" <<'PY'
import sys, zipfile
want = {
    "PelvicAssist.fmu": ["linux64/PelvicAssist.so", "win64/PelvicAssist.dll",
                         "aarch64-linux/PelvicAssist.so"],
    "PelvicAssist-fmi3.fmu": ["x86_64-linux/PelvicAssist.so", "x86_64-windows/PelvicAssist.dll",
                              "aarch64-linux/PelvicAssist.so"],
}
for fmu, libs in want.items():
    names = set(zipfile.ZipFile(f"{sys.argv[1]}/{fmu}").namelist())
    missing = [l for l in libs if f"binaries/{l}" not in names]
    if missing:
        sys.exit(f"cross-build: {fmu} lacks {missing}")
    print(f"cross-build: {fmu}: binaries/{{{', '.join(l.split('/')[0] for l in libs)}}}")
PY
echo "cross-build: done ($(elapsed))"
