#!/usr/bin/env bash
# Validation of the transient EHL solver and the damping values: Figures 6-8 of the paper, the
# numerical-error estimates (two grids, two time steps), elliptical contacts, the no-damping checks, grid and
# time convergence of C, the observed order of convergence of C, and the 129^2 benchmark.
#   scripts/ehl_damping_validate.sh [all|fig7|fig8|fig6|kappa|checks|convergence|sensitivity|bench|order|impedance] ...
#   scripts/ehl_damping_validate.sh --help
# Sections:
#   order  observed order of convergence of C (not part of `all`: ~18 min per Omega on the 2-vCPU VM):
#          M = 200, L = 10, kappa = 1 with the settings of the table's damping jobs (configs/sweep_default.toml:
#          lift 0.05, T_end 10, alpha_ref 1e-8), for each Omega of ORDER_OMEGA: grids 65, 129, 257 at the
#          fixed 129^2 time step dT = dX_129 (the spatial series, as the estimator's coarse-grid run), grids
#          65, 129, 257 at their own dT = dX (space and time refined together), and 129^2 at dT, dT/2, dT/4
#          (the temporal series); observed orders p = log2((C1 - C2)/(C2 - C3)) in $OUT/order_summary.csv, the
#          runs in $OUT/order.csv (scripts/ehl_damping_order.py). Runs are sequential; a run already in
#          $OUT/order.jsonl (same arguments, converged) is not repeated.
#   impedance  dynamic stiffness k(w) and damping C(w) by forced oscillation (not part of `all`: about 1 h on the
#          2-vCPU VM): M = 200, L = 10, kappa = 1 (alpha_ref 2.2e-8, as Figure 7), `ehl_tables impedance` at
#          each grid of IMPEDANCE_GRIDS (default "65 129 257") and frequency of IMPEDANCE_W (default
#          "0.5 1 2 2.5 3 3.04 3.5 4.5 6.28 9"; 3.04 = the free oscillation at Omega = 2.5), one CSV per (grid, w) in $OUT/impedance/ (an existing file is not
#          recomputed; each run also repeats the w -> 0 steady solves), merged into $OUT/impedance.csv and plotted to $OUT/impedance.png
#          (scripts/ehl_plot_impedance.py) with the w -> 0 limits from steady solves and the free-release
#          fits of $OUT/*.jsonl at w = Omega sqrt(k).
# Environment: EHL_TABLES (ehl_tables binary; default build/release), GRID (default 129), OUT (default
#              results/ehl_damping), JOBS (parallel runs, default 1; use 1 for the benchmark),
#              ORDER_OMEGA (default "5.130199320647456 2.5"), ORDER_ALPHA_REF (default 1e-8, the table's),
#              ORDER_SERIES (default "space time both"), ORDER_TIME_FACTORS (time steps of the temporal
#              series as fractions of dT, default "0.5 0.25"; "0.5 0.25 0.125" adds dT/8), ORDER_ARGS (extra
#              transient arguments of every order run, e.g. "--tol-force 2e-6 --tol-delta 2e-7" to check the
#              iteration error; use another OUT for them).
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
case "${1:-}" in -h | --help) sed -n '2,/^set -euo/p' "${BASH_SOURCE[0]}" | sed '$d; s/^# \{0,1\}//'; exit 0 ;; esac
sections=("$@")
[ ${#sections[@]} -eq 0 ] && sections=(all)
for s in "${sections[@]}"; do
  case "$s" in all | fig7 | fig8 | fig6 | kappa | checks | convergence | sensitivity | bench | order | impedance) ;;
  *) echo "ehl_damping_validate: unknown section '$s' (see --help)" >&2; exit 2 ;; esac
done
[ -x "$EHL_TABLES" ] || { echo "ehl_damping_validate: no ehl_tables binary at $EHL_TABLES (build it or set EHL_TABLES)" >&2; exit 1; }
mkdir -p "$OUT"
want() { for s in "${sections[@]}"; do [ "$s" = all ] || [ "$s" = "$1" ] && return 0; done; return 1; }
want_only() { for s in "${sections[@]}"; do [ "$s" = "$1" ] && return 0; done; return 1; }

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
if want_only order; then # observed order of convergence of C (space, time, both) at the table's settings
  file="$OUT/order.jsonl"
  touch "$file"
  # order_run <series> <args>: one `ehl_tables transient <args> --json` unless already in $file (converged)
  order_run() {
    local series="$1" args="$2"
    if $PY -c 'import json,sys; sys.exit(0 if any(d.get("args") == sys.argv[2] and d.get("converged") for d in map(json.loads, filter(str.strip, open(sys.argv[1])))) else 1)' "$file" "$args"; then
      echo "   (done) ehl_tables transient $args --json"
      return 0
    fi
    echo "   ehl_tables transient $args --json"
    "$EHL_TABLES" transient $args --json 2>/dev/null |
      $PY -c 'import json,sys; d=json.load(sys.stdin); d["args"]=sys.argv[1]; d["series"]=sys.argv[2]; print(json.dumps(d))' "$args" "$series" >> "$file" ||
      echo "{\"failed_args\": \"$args\", \"series\": \"$series\"}" >> "$file"
  }
  echo "== order -> $file"
  for om in ${ORDER_OMEGA:-5.130199320647456 2.5}; do
    base="--M 200 --L 10 --kappa 1 --omega $om --lift 0.05 --t-end 10 --alpha-ref ${ORDER_ALPHA_REF:-1e-8}${ORDER_ARGS:+ $ORDER_ARGS}"
    order_run base "$base --grid 129"
    dx=$($PY -c 'import json,sys; print(repr([d for d in map(json.loads, filter(str.strip, open(sys.argv[1]))) if d.get("args") == sys.argv[2]][-1]["dx"]))' "$file" "$base --grid 129")
    for series in ${ORDER_SERIES:-space time both}; do
      case "$series" in
      space) for n in 65 257; do order_run space "$base --grid $n --dt $dx"; done ;;
      time) for f in ${ORDER_TIME_FACTORS:-0.5 0.25}; do order_run time "$base --grid 129 --dt $($PY -c "print(repr($dx*$f))")"; done ;;
      both) for n in 65 257; do order_run both "$base --grid $n"; done ;;
      *) echo "ehl_damping_validate: unknown ORDER_SERIES entry '$series'" >&2; exit 2 ;;
      esac
    done
  done
  $PY "$here/ehl_damping_order.py" "$file" "$OUT/order.csv" "$OUT/order_summary.csv"
fi
if want_only impedance; then # forced oscillation: k(w), C(w) at M = 200, L = 10, kappa = 1
  mkdir -p "$OUT/impedance"
  echo "== impedance -> $OUT/impedance/"
  for n in ${IMPEDANCE_GRIDS:-65 129 257}; do
    for w in ${IMPEDANCE_W:-0.5 1 2 2.5 3 3.04 3.5 4.5 6.28 9}; do
      f="$OUT/impedance/g${n}_w${w}.csv"
      if [ -s "$f" ]; then echo "   (done) $f"; continue; fi
      echo "   ehl_tables impedance --M 200 --L 10 --kappa 1 --grid $n --w $w --out $f"
      "$EHL_TABLES" impedance --M 200 --L 10 --kappa 1 --grid "$n" --w "$w" --out "$f" > /dev/null 2>&1 ||
        { [ -s "$f" ] && echo "   (not converged: $f records why)"; } || echo "   (failed, no output: $f)"
    done
  done
  # free releases of the same case at several Omega (129^2): their least-squares C beside C(w)
  for om in 1.5 2.5 3.5 5.130199320647456 7.5; do
    echo "--M 200 --L 10 --kappa 1 --omega $om --grid 129 --lift 0.05 --t-end 10"
  done | run_cases impedance_free
  $PY "$here/ehl_plot_impedance.py" "$OUT" "$OUT/impedance.csv" "$OUT/impedance.png"
fi
$PY "$here/ehl_damping_report.py" "$OUT" > "$OUT/report.md"
echo "report: $OUT/report.md"
