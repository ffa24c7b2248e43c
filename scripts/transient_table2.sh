#!/usr/bin/env bash
# Table 2 of the paper (modal damping of the DGBB 6202 at 100 N axial, c = 100 N s/m per contact) with
# the transient analysis, side by side with the paper, plus Figure 13 and the small-amplitude
# energy check of the undamped bearing. Measured, not tuned: the defaults of configs/6202.toml.
#   1. 0.5 s at 200 kHz (the [transient] defaults): results/6202_table2/
#   2. 11 s (0.5 s discarded), 2^19-sample segments (0.38 Hz), 1e-6 N: results/6202_table2_long/
#      (resolves the out-of-plane flexural mode; the tilting mode stays unresolved, see docs/bearing_transients.md)
#   3. bench_transient energy: undamped, dry (0 rpm), 1e5 steps
# usage: scripts/transient_table2.sh [build dir]   (default build/release; 56 s on 2 cores, 2026-12-22)
set -euo pipefail
case "${1:-}" in -h | --help) awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"; exit 0 ;; esac
cd "$(dirname "$0")/.."
build="${1:-build/release}"
sim="$build/bearing_sim/bearing_sim"
bench="$build/bench/bench_transient"
common=(--set operating.axial_load=100 --set contact.damping=fixed --set contact.damping_value=100)
mkdir -p results/6202_table2 results/6202_table2_long
"$sim" transient configs/6202.toml "${common[@]}" --out results/6202_table2 --json > results/6202_table2/transient.json
"$sim" transient configs/6202.toml "${common[@]}" --set transient.duration=11 --set transient.discard=0.5 \
    --set transient.segment=524288 --set transient.amplitude=1e-6 --set transient.store=none \
    --out results/6202_table2_long --json > results/6202_table2_long/transient.json
/usr/bin/python3 scripts/plot_transient.py results/6202_table2
/usr/bin/python3 scripts/plot_transient.py results/6202_table2 --mode radial --out results/6202_table2/radial
/usr/bin/python3 - results/6202_table2/transient.json results/6202_table2_long/transient.json <<'PY'
import json, math, sys
paper = [("tilting", 1.0, 0.001), ("axial", 3.8, 0.02), ("radial", 9.8, 0.06),
         ("flexural out-of-plane", 11.8, 0.01), ("flexural in-plane", 13.6, 0.07)]
runs = [json.load(open(p)) for p in sys.argv[1:]]
def g(v, resolved=True):
    if v is None or (isinstance(v, float) and math.isnan(v)): return "-"
    return ("%.3g" % v) + ("" if resolved else "*")
print("Table 2 (F_a = 100 N, c = 100 N s/m per contact, 0 rpm)")
print("| mode | paper f [kHz] | paper zeta | ours f [kHz] | zeta eigen | zeta projection | 0.5 s: real part | 0.5 s: half power | 11 s: real part | 11 s: half power |")
print("|---|---|---|---|---|---|---|---|---|---|")
for label, fp, zp in paper:
    ms = [next(m for m in r["modes"] if m["label"] == label and m["excited"]) for r in runs]
    a, b = ms
    print(f"| {label} | {fp} | {zp} | {a['f_hz']/1e3:.2f} | {g(a['zeta_eigen'])} | {g(a['zeta_projection'])} | "
          f"{g(a['zeta_real_part'], a['resolved'])} | {g(a['zeta_half_power'], a['resolved'])} | "
          f"{g(b['zeta_real_part'], b['resolved'])} | {g(b['zeta_half_power'], b['resolved'])} |")
print("* unresolved: half-power bandwidth below 4 FRF lines (resolution %.3g Hz / %.3g Hz): an upper bound set by the resolution"
      % (runs[0]["frf_resolution_hz"], runs[1]["frf_resolution_hz"]))
for r, name in zip(runs, ("0.5 s", "11 s")):
    n = r["newmark"]
    print(f"{name}: {n['steps']} Newmark steps in {n['wall_s']:.1f} s wall ({n['steps_per_s']:.0f} steps/s), "
          f"max ball excursion {r['max_ball_excursion_m']:.2e} m, max relative approach change {r['max_relative_approach_change']:.2e}")
PY
echo "== energy of the undamped bearing (dry contacts at 0 rpm, 60 N), 1e5 steps of 1.25 us"
for a in 1e-9 1e-8 1e-7; do
    "$bench" energy --set contact.damping=none --amplitude "$a" | grep -E 'displacement_scale|vibration|approach|energy|drift'
done
