#!/usr/bin/env bash
# cargo's runner for x86_64-pc-windows-gnu test binaries (CARGO_TARGET_X86_64_PC_WINDOWS_GNU_RUNNER):
# runs the binary under Wine, in the prefix $WINEPREFIX (default <target>/wine-prefix), with the
# test-only ProcessPrng stand-in (tests/c_host/process_prng.c) next to it: Wine before 8.13 has
# no ProcessPrng in bcryptprimitives.dll, which Rust's standard library (>= 1.78) imports, so
# no Rust binary would start. Windows 10 and newer have it; the stand-in is never shipped.
set -euo pipefail
exe=$1
shift
root="$(cd "$(dirname "$0")/.." && pwd)"
target="${CARGO_TARGET_DIR:-$root/target}"
shim="$(dirname "$exe")/bcryptprimitives.dll"
if [ ! -f "$shim" ] || [ "$root/tests/c_host/process_prng.c" -nt "$shim" ]; then
  x86_64-w64-mingw32-gcc -O1 -Wall -shared -o "$shim" "$root/tests/c_host/process_prng.c" \
    "$root/tests/c_host/process_prng.def" -ladvapi32
fi
export WINEPREFIX="${WINEPREFIX:-$target/wine-prefix}" WINEDEBUG="${WINEDEBUG:--all}"
export WINEDLLOVERRIDES="bcryptprimitives=n"
exec wine "$exe" "$@"
