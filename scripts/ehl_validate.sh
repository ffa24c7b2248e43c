#!/usr/bin/env bash
# Validation of the steady EHL solver at the paper's grid (257^2 by default).
#   scripts/ehl_validate.sh [all|grid|nijenbanning|fits|closure|figure3|sweep|inlet] ...
# (inlet is not part of all: the scan of the inlet extent X_in behind the kappa = 0.05 fit deviation,
#  270 solves at GRID, 230 s of solver time at 257^2, under 5 min with JOBS=2; the inlets are
#  FIXED_INLETS of ehl_validate_report.py; run it by name)
# Environment: EHL_TABLES (path of the ehl_tables binary), GRID (default 257), SWEEP_GRID (default 129),
#              OUT (default results/ehl_validation), JOBS (parallel solves, default 1).
# Writes one JSON object per solve (ehl_tables solve --json) to $OUT/<section>.jsonl and the Markdown report
# $OUT/report.md (scripts/ehl_validate_report.py). Every solve is run exactly as printed in the log.
set -euo pipefail
case "${1:-}" in -h | --help) awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"; exit 0 ;; esac
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
EHL_TABLES="${EHL_TABLES:-$root/build/release/ehl_tables/ehl_tables}"
GRID="${GRID:-257}"
SWEEP_GRID="${SWEEP_GRID:-129}"
OUT="${OUT:-$root/results/ehl_validation}"
JOBS="${JOBS:-1}"
PY=/usr/bin/python3
[ -x "$EHL_TABLES" ] || { echo "ehl_validate: no ehl_tables binary at $EHL_TABLES (build it or set EHL_TABLES)" >&2; exit 1; }
mkdir -p "$OUT"
sections=("$@")
[ ${#sections[@]} -eq 0 ] && sections=(all)

# run_cases <section> : reads "args" lines on stdin, runs `ehl_tables solve <args> --json`, one JSON per line;
# prints "[done/total] args" on stderr as each solve finishes
run_cases() {
  local name="$1" file="$OUT/$1.jsonl" list
  list="$(cat)"
  : > "$file"
  local total
  total=$(printf '%s\n' "$list" | grep -c . || true)
  echo "== $name -> $file ($total solves, $JOBS at a time)"
  # sh -c arguments: $0 solver, $1 python, $2 output file, $3 total, $4 the solve's arguments (word-split on
  # purpose); a solve without JSON output leaves {"failed_args": ...}; the count is that of the lines written
  printf '%s\n' "$list" | xargs -P "$JOBS" -I{} sh -c '
    if out="$("$0" solve $4 --json 2>/dev/null | "$1" -c "import json, sys; print(json.dumps(json.load(sys.stdin)))")"
    then printf "%s\n" "$out" >> "$2"; else printf "{\"failed_args\": \"%s\"}\n" "$4" >> "$2"; fi || exit 255
    echo "[$(grep -c . "$2")/$3] $4" >&2' "$EHL_TABLES" "$PY" "$file" "$total" {}
}

want() { for s in "${sections[@]}"; do [ "$s" = all ] || [ "$s" = "$1" ] && return 0; done; return 1; }
want_named() { for s in "${sections[@]}"; do [ "$s" = "$1" ] && return 0; done; return 1; }

if want grid; then
  for n in 65 129 257 513; do echo "--M 200 --L 10 --kappa 1 --grid $n"; done | JOBS=1 run_cases grid
fi
if want nijenbanning; then
  for M in 20 50 100 200 500; do for L in 5 10 20; do
    echo "--M $M --L $L --kappa 1 --grid $GRID --viscosity barus --density incompressible"
  done; done | run_cases nijenbanning
fi
if want fits; then
  for M in 20 50 100 200 500 1000; do for L in 0 1 2.5 5 10; do echo "--M $M --L $L --kappa 1 --grid $GRID"; done; done
  for k in 0.22 0.05; do for M in 50 100 200 500 1000; do for L in 0 1 2.5 5 10; do
    echo "--M $M --L $L --kappa $k --grid $GRID"; done; done; done
fi > "$OUT/fits.args" || true
if want fits; then run_cases fits < "$OUT/fits.args"; fi
if want closure; then
  for k in 1 0.22 0.05; do for a in 1.1e-8 2.2e-8 4.4e-8; do for c in "200 10" "1000 10" "50 5"; do
    set -- $c; echo "--M $1 --L $2 --kappa $k --grid $GRID --alpha-ref $a"; done; done; done | run_cases closure
  # domain sensitivity (inlet and side extent) for the small-kappa cases
  for c in "50 5 0.05" "200 10 0.05" "200 10 0.22" "200 10 1"; do set -- $c
    for d in "" "--x-in -6" "--x-in -12" "--y-half 2" "--y-half 5"; do echo "--M $1 --L $2 --kappa $3 --grid $GRID $d"; done
  done | run_cases domain
fi
if want figure3; then
  "$EHL_TABLES" solve --M 250 --L 10 --kappa 0.05 --grid "$GRID" --out "$OUT/figure3.h5" --json > "$OUT/figure3.json"
  "$PY" "$here/ehl_plot_case.py" "$OUT/figure3.h5" "$OUT/figure3.png"
fi
if want_named inlet; then
  # Delta_inf against the inlet extent at fixed x_out, y_half (the rule's) for the fitted kappa = 0.22, 0.05:
  # the report finds the X_in at which Delta_inf equals the fit (eqs 23-26), i.e. the inlet the fit implies
  inlets="$("$PY" -c "import sys; sys.path.insert(0, sys.argv[1]); from ehl_validate_report import FIXED_INLETS
print(' '.join('%g' % x for x in FIXED_INLETS))" "$here")"
  for k in 0.22 0.05; do for M in 50 100 200 500 1000; do for L in 0 5 10; do
    for x in rule $inlets; do
      if [ "$x" = rule ]; then echo "--M $M --L $L --kappa $k --grid $GRID"; else echo "--M $M --L $L --kappa $k --grid $GRID --x-in $x"; fi
    done
  done; done; done | run_cases inlet
  "$PY" "$here/ehl_plot_inlet.py" "$OUT" "$OUT/inlet_scan.png"
fi
if want sweep; then
  for k in 1 0.22 0.1 0.05; do for L in 0 1 2.5 5 10 25; do for M in 5 10 20 50 100 200 500 1000 2000 5000; do
    echo "--M $M --L $L --kappa $k --grid $SWEEP_GRID"; done; done; done | run_cases sweep
fi
"$PY" "$here/ehl_validate_report.py" "$OUT" > "$OUT/report.md"
echo "report: $OUT/report.md"
