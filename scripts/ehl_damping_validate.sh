#!/usr/bin/env bash
# Validation of the transient EHL solver and the damping values (issue 6): Figures 6-8 of the paper, the
# numerical-error estimates (two grids, two time steps), elliptical contacts, the no-damping checks, grid and
# time convergence of C, and the 129^2 benchmark.
#   scripts/ehl_damping_validate.sh [all|fig7|fig8|fig6|kappa|checks|convergence|sensitivity|bench] ...
# Environment: EHL_TABLES (ehl_tables binary; default build/release), GRID (default 129), OUT (default
#              results/ehl_damping), JOBS (parallel runs, default 1; use 1 for the benchmark).
# Each run is `ehl_tables transient ... --json` exactly as printed; one JSON object per line in
# $OUT/<section>.jsonl, HDF5 histories for the figures, PNG plots (scripts/ehl_plot_transient.py) and the
# Markdown report $OUT/report.md (scripts/ehl_damping_report.py).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
EHL_TABLES="${EHL_TABLES:-$root/build/release/ehl_tables/ehl_tables}"
GRID="${GRID:-129}"
OUT="${OUT:-$root/results/ehl_damping}"
JOBS="${JOBS:-1}"
PY=/usr/bin/python3
[ -x "$EHL_TABLES" ] || { echo "ehl_damping_validate: no ehl_tables binary at $EHL_TABLES (build it or set EHL_TABLES)" >&2; exit 1; }
mkdir -p "$OUT"
sections=("$@")
[ ${#sections[@]} -eq 0 ] && sections=(all)
want() { for s in "${sections[@]}"; do [ "$s" = all ] || [ "$s" = "$1" ] && return 0; done; return 1; }

# run_cases <section> : reads argument lines on stdin, runs `ehl_tables transient <args> --json`, one JSON per line
run_cases() {
  local name="$1" file="$OUT/$1.jsonl"
  : > "$file"
  cat > "$OUT/$name.args"
  echo "== $name -> $file"
  sed 's/^/   ehl_tables transient /; s/$/ --json/' "$OUT/$name.args"
  xargs -P "$JOBS" -I{} sh -c "\"$EHL_TABLES\" transient {} --json 2>/dev/null | $PY -c 'import json,sys; d=json.load(sys.stdin); d[\"args\"]=sys.argv[1]; print(json.dumps(d))' '{}' || echo '{\"failed_args\": \"{}\"}'" \
    < "$OUT/$name.args" >> "$file"
}

if want fig7; then # Figure 7: M = 200, L = 10, Omega = 2.5 (the paper: C ~ 0.005)
  echo "--M 200 --L 10 --kappa 1 --omega 2.5 --grid $GRID --lift 0.05 --t-end 10 --error-estimate --out $OUT/fig7.h5" |
    run_cases fig7
  $PY "$here/ehl_plot_transient.py" fig7 "$OUT/fig7.h5" "$OUT/fig7.png"
fi
if want fig8; then # Figure 8: Omega = 5.13, C vs eq 11 for M in [20, 500], L in [0, 10]
  for L in 0 1 2.5 5 10; do for M in 20 50 100 200 500; do
    echo "--M $M --L $L --kappa 1 --omega 5.13 --grid $GRID --lift 0.05 --t-end 10 --error-estimate"
  done; done | run_cases fig8
  $PY "$here/ehl_plot_transient.py" fig8 "$OUT/fig8.jsonl" "$OUT/fig8.png"
fi
if want fig6; then # Figure 6: film modulations, M = 200, L = 10, Omega = 10 (snapshot at T = 6)
  for n in 129 257; do
    echo "--M 200 --L 10 --kappa 1 --omega 10 --grid $n --lift 0.05 --t-end 6 --snapshot 6 --out $OUT/fig6_$n.h5"
  done | run_cases fig6
  for n in 129 257; do $PY "$here/ehl_plot_transient.py" fig6 "$OUT/fig6_$n.h5" "$OUT/fig6_$n.png"; done
fi
if want kappa; then # elliptical contacts: does the numerical part stay below 20 % of C?
  for k in 0.5 0.22 0.1; do
    echo "--M 200 --L 10 --kappa $k --omega 5.13 --grid $GRID --lift 0.05 --t-end 10 --error-estimate"
  done | run_cases kappa
fi
if want checks; then # runs without physical damping: the method's own damping
  { echo "--M 200 --L 10 --kappa 1 --omega 5.13 --grid $GRID --lift 0.05 --t-end 10 --quasi-static"
    echo "--M 200 --L 10 --kappa 0.22 --omega 5.13 --grid $GRID --lift 0.05 --t-end 10 --quasi-static"
    echo "--M 200 --L 10 --kappa 1 --omega 5.13 --grid $GRID --velocity 0.3 --lift 0 --t-end 10"; } | run_cases checks
fi
if want convergence; then # grid and time-step convergence of C at M = 200, L = 10, Omega = 5.13
  for n in 65 129 257; do
    dx=$($PY -c "print(6.0/($n-1))")
    for f in 1 0.5; do
      echo "--M 200 --L 10 --kappa 1 --omega 5.13 --grid $n --lift 0.05 --t-end 10 --dt $($PY -c "print($dx*$f)")"
    done
  done | JOBS=1 run_cases convergence
fi
if want sensitivity; then # Figure 7 case: closure (alpha_ref of the table), fit window, lift amplitude
  { echo "--M 200 --L 10 --kappa 1 --omega 2.5 --grid $GRID --lift 0.05 --t-end 10 --alpha-ref 1e-8"
    echo "--M 200 --L 10 --kappa 1 --omega 2.5 --grid $GRID --lift 0.05 --t-end 4"
    echo "--M 200 --L 10 --kappa 1 --omega 2.5 --grid $GRID --lift 0.02 --t-end 10"
    echo "--M 200 --L 10 --kappa 1 --omega 5.13 --grid $GRID --lift 0.05 --t-end 3"; } | run_cases sensitivity
fi
if want bench; then # performance: one 129^2 case to T = 10 (target <= 60 s on one core)
  echo "--M 200 --L 10 --kappa 1 --omega 5.13 --grid 129 --lift 0.05 --t-end 10" | JOBS=1 run_cases bench
fi
$PY "$here/ehl_damping_report.py" "$OUT" > "$OUT/report.md"
echo "report: $OUT/report.md"
