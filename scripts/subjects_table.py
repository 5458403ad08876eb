"""The table of docs/subjects/README.md from the reports of `stability --subjects fukuchi`
(the JSON files in the folder given): per design, for how many subjects it stays stable."""
import glob
import json
import os
import sys

print("| design (docs/study) | ability | support (% BW) | stable on | ρ over the subjects "
      "| fewest perturbed starts back | fewest cycles held | worst-angle RMS of the last cycle (°) "
      "| not stable for |")
print("|---|---|---|---|---|---|---|---|---|")
for f in sorted(glob.glob(os.path.join(sys.argv[1], "*.json"))):
    r = json.load(open(f))
    subs = r["subjects"]
    rob = [s["robustness"] for s in subs]
    rhos = [x["gait"]["spectral_radius"] for x in rob if x.get("gait")]
    nogait = sum(1 for x in rob if not x.get("gait"))
    rms = [max(x["long_run_last_rms_deg"]) for x in rob if x.get("long_run_last_rms_deg")]
    fails = [s["subject"].replace("fukuchi_", "") for s in subs if not s["stable"]]
    rho = f"{min(rhos):.3f}–{max(rhos):.3f}" if rhos else ""
    if nogait:
        rho += f" (no periodic gait found for {nogait})"
    rms_text = f"{min(rms):.2f}–{max(rms):.2f}" if rms else ""
    print(f"| {os.path.basename(f)[:-5]} | {r['ability']:.0%} | {100 * r['support_fraction_bw']:.1f} "
          f"| {r['stable_count']} of {len(subs)} | {rho} | {min(x['returned'] for x in rob)}/62 "
          f"| {min(x['long_run_cycles_completed'] for x in rob)}/100 | {rms_text} "
          f"| {', '.join(fails) if fails else '—'} |")
