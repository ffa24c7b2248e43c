#!/usr/bin/env bash
# `ehl_tables impedance --method linear|time` (CTest label unit, 33^2, M = 50, L = 10, kappa = 1, a few
# seconds): both methods print the same JSON keys plus "method" (default time); the linear k, C agree with
# the forced oscillation at w = 1 (dT = dX: k within 0.5 %, C within 3 %); --quasi-static gives C = 0 in the
# linear method; a grid above 65 and an unknown method are errors naming the option.
# usage: impedance_method_test.sh <ehl_tables> <workdir>
set -euo pipefail
exe="$1"
work="$2"
PY=/usr/bin/python3
rm -rf "$work"
mkdir -p "$work"
args=(--M 50 --L 10 --kappa 1 --grid 33 --w 1)
echo "== ehl_tables impedance ${args[*]} --json (time, the default)"
"$exe" impedance "${args[@]}" --json > "$work/time.json"
echo "== ehl_tables impedance ${args[*]} --method linear --json --out linear.csv"
"$exe" impedance "${args[@]}" --method linear --json --out "$work/linear.csv" > "$work/linear.json"
echo "== ehl_tables impedance ${args[*]} --method linear --quasi-static --json"
"$exe" impedance "${args[@]}" --method linear --quasi-static --json > "$work/quasi.json"
"$PY" - "$work" <<'PY'
import json, sys

work = sys.argv[1]
errors = []


def check(cond, what):
    if not cond:
        errors.append(what)


t = json.load(open(f"{work}/time.json"))
l = json.load(open(f"{work}/linear.json"))
q = json.load(open(f"{work}/quasi.json"))
check(t.get("method") == "time", f"default method: {t.get('method')}")
check(l.get("method") == "linear", f"linear method: {l.get('method')}")
check(sorted(t.keys()) == sorted(l.keys()), f"top-level keys differ: {sorted(t.keys())} / {sorted(l.keys())}")
check(len(l["points"]) == 1 and len(t["points"]) == 1, "one point per w")
check(sorted(t["points"][0].keys()) == sorted(l["points"][0].keys()), "point keys differ")
check(sorted(t["low_frequency"].keys()) == sorted(l["low_frequency"].keys()), "low_frequency keys differ")
pt, pl = t["points"][0], l["points"][0]
check(pl["converged"] and pt["converged"] and l["converged"], "not converged")
check(abs(pl["k"] / pt["k"] - 1) < 5e-3, f"k: linear {pl['k']} time {pt['k']}")
check(abs(pl["C"] / pt["C"] - 1) < 3e-2, f"C: linear {pl['C']} time {pt['C']}")
check(abs(l["low_frequency"]["k0"] / t["low_frequency"]["k0"] - 1) < 5e-3, "k0")
check(abs(l["low_frequency"]["C0"] / t["low_frequency"]["C0"] - 1) < 1e-2, "C0")
check(q["points"][0]["C"] == 0.0, f"quasi-static C = {q['points'][0]['C']}")
check(abs(q["points"][0]["k"] / l["low_frequency"]["k0"] - 1) < 1e-9, "quasi-static k = k0")
csv = open(f"{work}/linear.csv").read()
check("method linear" in csv and "\n1," in csv.replace("\r", ""), "CSV provenance or row")
print(f"time: k {pt['k']:.6f} C {pt['C']:.6f}; linear: k {pl['k']:.6f} C {pl['C']:.6f}; "
      f"k0 {l['low_frequency']['k0']:.6f} / {t['low_frequency']['k0']:.6f}, "
      f"C0 {l['low_frequency']['C0']:.6f} / {t['low_frequency']['C0']:.6f}")
if errors:
    print("FAILED:\n  " + "\n  ".join(errors))
    sys.exit(1)
PY
echo "== errors"
for bad in "--grid 129|--method linear" "--method frequency|--method"; do
    opt="${bad%%|*}"
    key="${bad##*|}"
    if "$exe" impedance --M 50 --L 10 --kappa 1 --w 1 --method linear $opt > "$work/err.out" 2> "$work/err.txt"; then
        echo "FAILED: $opt accepted"
        exit 1
    fi
    grep -q -- "$key" "$work/err.txt" || { echo "FAILED: $opt: message does not name $key"; cat "$work/err.txt"; exit 1; }
done
echo "impedance --method: all checks passed"
