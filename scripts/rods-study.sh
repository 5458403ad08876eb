#!/usr/bin/env bash
# The rod-count question (docs/rods/README.md): the sweep of sweeps/rods.json (the stable
# objective with dampers, n = 1..8 rods, abilities 30/60/90 %, seeds 1/101/201), then its
# report, summary and figure copied into docs/rods/ and the README's table printed
# (scripts/rods-table.py).
#
# Usage: bash scripts/rods-study.sh [SWEEP_DIR]   (after `cargo build --release`)
#   SWEEP_DIR   the sweep folder (jobs/, results/; default target/rods-study); a rerun resumes
#   RODS_BUDGET evaluations per job instead of the spec's `budget` (the folder keeps both
#               budgets' results apart: the budget is part of each job's hash)
#   RODS_WORKERS jobs at once (default 2)
# The first seed of every cell runs first, so that a stopped run still has every n and ability.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-target/rods-study}
exe="${CARGO_TARGET_DIR:-target}/release/pelvic-assist"
mkdir -p "$out"
# The spec as run (the budget replaced when asked), and its first-seed stage.
python3 - "$out" "${RODS_BUDGET:-}" <<'PY'
import json, sys
out, budget = sys.argv[1], sys.argv[2]
spec = json.load(open("sweeps/rods.json"))
if budget:
    spec["budget"] = int(budget)
json.dump(spec, open(f"{out}/rods.json", "w"), indent=1)
spec["seeds"] = spec["seeds"][:1]
json.dump(spec, open(f"{out}/rods-first-seed.json", "w"), indent=1)
PY
workers=${RODS_WORKERS:-2}
"$exe" sweep "$out/rods-first-seed.json" --out "$out" --workers "$workers"
"$exe" sweep "$out/rods.json" --out "$out" --workers "$workers"
mkdir -p docs/rods
for f in report.md report.html summary.csv rms_rho_vs_rods.png rms_rho_vs_rods.svg; do
  cp "$out/$f" "docs/rods/$f"
done
cp "$out/rods.json" docs/rods/spec.json
echo "rods-study: docs/rods/report.md; the table of docs/rods/README.md:"
python3 scripts/rods-table.py docs/rods/summary.csv
