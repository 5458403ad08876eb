#!/usr/bin/env python3
"""The table of docs/rods/README.md from a rods sweep's summary.csv (scripts/rods-study.sh).

Usage: python3 scripts/rods-table.py SUMMARY_CSV

One row per rod count n: over the three abilities, each ability's best seed (the sweep's
`best_seed` column): RMS of the three angles together, sqrt((psi^2 + theta^2 + phi^2)/3) in
degrees (min-max and mean), the Floquet radius rho, the support in % of body weight at each
ability, the dampers' power (W) and the best objective; "stable seeds" counts every job of
that n whose optimum has a stable periodic gait; "worst seed RMS" is the largest RMS of any
seed of that n (how far the seeds spread). Standard library only.
"""
import csv
import math
import sys
from collections import defaultdict


def rms3(row):
    return math.sqrt(
        sum(float(row[k]) ** 2 for k in ("rms_psi_deg", "rms_theta_deg", "rms_phi_deg")) / 3
    )


def span(values, fmt):
    lo, hi = min(values), max(values)
    return f"{fmt(lo)}–{fmt(hi)}"


def main(path):
    rows = list(csv.DictReader(open(path, newline="")))
    by_n = defaultdict(list)
    for r in rows:
        by_n[int(r["rods"])].append(r)
    print(
        "| rods n | RMS, 3 angles (°) | ρ | stable seeds | support (% BW) at 30 / 60 / 90 % "
        "| damper power (W) | best objective | worst seed RMS (°) |"
    )
    print("|---|---|---|---|---|---|---|---|")
    for n in sorted(by_n):
        jobs = by_n[n]
        best = sorted(
            (r for r in jobs if r["best_seed"] == "true"), key=lambda r: float(r["ability"])
        )
        label = f"**{n}** (paper)" if n == 6 else str(n)
        if not best:
            print(f"| {label} | no job with a result | | | | | | |")
            continue
        rms = [rms3(r) for r in best]
        rho = [float(r["spectral_radius"]) for r in best]
        stable = sum(r["stable"] == "true" for r in jobs)
        support = " / ".join(f"{100 * float(r['support_fraction_bw']):.0f}" for r in best)
        power = [float(r["damper_power_W"]) for r in best]
        objective = [float(r["objective"]) for r in best]
        worst = max(rms3(r) for r in jobs)
        print(
            f"| {label} | {span(rms, lambda v: f'{v:.1f}')} (mean {sum(rms) / len(rms):.1f}) "
            f"| {span(rho, lambda v: f'{v:.2f}')} | {stable}/{len(jobs)} | {support} "
            f"| {span(power, lambda v: f'{v:.1f}')} | {span(objective, lambda v: f'{v:.1e}')} "
            f"| {worst:.1f} |"
        )


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: rods-table.py SUMMARY_CSV")
    main(sys.argv[1])
