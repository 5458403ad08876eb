#!/usr/bin/env bash
# One device, many patients (docs/subjects/README.md): `stability --subjects fukuchi` on every
# damped stable optimum of a study's design files (DESIGN_DIR, default docs/study), at its case's
# ability, then the table.
# Usage: bash scripts/subjects-table.sh OUT_DIR [DESIGN_DIR]   (after `cargo build --release`;
# ~20 s per design)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:?usage: bash scripts/subjects-table.sh OUT_DIR [DESIGN_DIR]}
designs=${2:-docs/study}
mkdir -p "$out"
exe="${CARGO_TARGET_DIR:-target}/release/pelvic-assist"
for f in "$designs"/*_stable_dampers*.design.json; do
  b=$(basename "$f" .design.json)
  case $b in ability0_*) a=0;; ability30_*) a=0.3;; ability60_*) a=0.6;; ability90_*) a=0.9;; esac
  "$exe" stability --design "$f" --ability "$a" --subjects fukuchi --out "$out/$b.json" > "$out/$b.txt"
  echo "subjects-table: $b done"
done
python3 scripts/subjects_table.py "$out"
