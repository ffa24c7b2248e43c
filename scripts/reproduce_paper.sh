#!/usr/bin/env bash
# Reproduces every table and figure of Wijnant, Wensing & van Nijen (1999) with this project and writes the
# side-by-side report.
#
# usage: scripts/reproduce_paper.sh [--quick] [--out DIR] [--sweep] [--build DIR] [--ranks N]
#   --quick      coarse grids (steady 129^2, transient 65^2, no error estimates, 13 speeds)
#   --out DIR    output directory (default results/paper, or results/paper_quick with --quick)
#   --sweep      compute the EHL table with a fresh MPI sweep instead of using configs/tables/ehl_default.h5
#                (full: configs/sweep_default.toml, ~1.8 h on 2 cores; quick: a 672-case 65^2 sub-sweep,
#                ~20 cases/min per rank at its start, high-M cases slower)
#   --build DIR  build directory with the executables (default build/release, built if missing)
#   --ranks N    MPI ranks of --sweep (default: number of cores)
#
# With the shipped table the full run and --quick each take about a minute on 2 cores (2026-12-22).
# Writes DIR/report.md (Tables 1 and 2, key numbers as paper / ours / ratio, a caption per figure),
# DIR/key_numbers.json (what tests/regression checks), the PNGs of Figures 3-8 and 10-13, and the raw
# outputs of every step in DIR/ehl/ and DIR/bearing/. Each command run is echoed and logged in DIR/commands.log.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
quick=0
sweep=0
out=""
build="$root/build/release"
ranks="$(nproc)"
while [ $# -gt 0 ]; do
    case "$1" in
        --quick) quick=1 ;;
        --sweep) sweep=1 ;;
        --out) out="$2"; shift ;;
        --build) build="$2"; shift ;;
        --ranks) ranks="$2"; shift ;;
        -h|--help) awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"; exit 0 ;;
        *) echo "reproduce_paper: unknown argument '$1' (see --help)" >&2; exit 2 ;;
    esac
    shift
done
[ -n "$out" ] || { [ $quick = 1 ] && out="$root/results/paper_quick" || out="$root/results/paper"; }
mkdir -p "$out"
out="$(cd "$out" && pwd)"
PY=/usr/bin/python3
ehl="$build/ehl_tables/ehl_tables"
sim="$build/bearing_sim/bearing_sim"
if [ ! -x "$ehl" ] || [ ! -x "$sim" ]; then
    [ "$build" = "$root/build/release" ] || { echo "reproduce_paper: no executables in $build" >&2; exit 1; }
    "$root/scripts/build.sh" release
fi
mkdir -p "$out/ehl" "$out/bearing"
: > "$out/commands.log"
start=$(date +%s)
step_start=$start
declare -a timing=()
run() { # echo, log and run a command
    echo "+ $*" | tee -a "$out/commands.log" >&2
    "$@"
}
step() { # close the previous step's timing and announce the next
    local now
    now=$(date +%s)
    [ ${#timing[@]} -eq 0 ] || timing[-1]="${timing[-1]}:$((now - step_start))"
    step_start=$now
    timing+=("$1")
    echo "== $1" >&2
}
cfg="$root/configs/6202.toml"
if [ $quick = 1 ]; then
    steady_grid=129; tr_grid=65; estimate=(); speeds=13
else
    steady_grid=257; tr_grid=129; estimate=(--error-estimate); speeds=60
fi

# 1. EHL table: shipped, or a fresh sweep
table="$root/configs/tables/ehl_default.h5"
if [ $sweep = 1 ]; then
    step "EHL table sweep"
    export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
    sweep_cfg="$root/configs/sweep_default.toml"
    sets=()
    if [ $quick = 1 ]; then
        sets=(--set solver.grid=65 --set solver.fine_grid=65 --set axes.M_count=16
              --set "axes.kappa=[0.05, 0.075, 0.11, 0.15, 0.22, 1.0]" --set "axes.L=[0.0, 2.5, 5.0, 10.0, 15.0, 20.0, 25.0]"
              --set damping.enabled=false)
    fi
    table="$out/ehl/table.h5"
    rm -rf "$table.journal"
    run mpirun -n "$ranks" --oversubscribe "$ehl" sweep "$sweep_cfg" --out "$table" "${sets[@]}"
fi
echo "$table" > "$out/ehl/table_used.txt"
run "$ehl" info "$table" > "$out/ehl/table_info.txt"

# 2. Figure 3: steady P and H, M = 250, L = 10, kappa = 0.05
step "Figure 3 (steady EHL, ${steady_grid}^2)"
run "$ehl" solve --M 250 --L 10 --kappa 0.05 --grid "$steady_grid" --out "$out/ehl/fig3.h5" --json > "$out/ehl/fig3.json"
run "$PY" "$here/ehl_plot_case.py" "$out/ehl/fig3.h5" "$out/fig3_pressure_film.png"

# 3. Figures 6, 7, 8: transient EHL and damping
step "Figure 7 (transient EHL, C(200, 10), ${tr_grid}^2)"
run "$ehl" transient --M 200 --L 10 --kappa 1 --omega 2.5 --grid "$tr_grid" --lift 0.05 --t-end 10 "${estimate[@]}" \
    --out "$out/ehl/fig7.h5" --json > "$out/ehl/fig7.json"
run "$PY" "$here/ehl_plot_transient.py" fig7 "$out/ehl/fig7.h5" "$out/fig7_transient_response.png"
step "Figure 6 (film modulations, ${tr_grid}^2)"
run "$ehl" transient --M 200 --L 10 --kappa 1 --omega 10 --grid "$tr_grid" --lift 0.05 --t-end 6 --snapshot 6 \
    --out "$out/ehl/fig6.h5" --json > "$out/ehl/fig6.json"
run "$PY" "$here/ehl_plot_transient.py" fig6 "$out/ehl/fig6.h5" "$out/fig6_film_modulations.png"
step "Figure 8 (C vs eq 11)"
if [ $quick = 0 ] && "$PY" -c "import h5py,sys; sys.exit(0 if '/damping' in h5py.File(sys.argv[1], 'r') else 1)" "$table"; then
    echo "Figure 8 from the table's damping section" >&2
    run "$PY" "$here/ehl_plot_transient.py" fig8 "$table" "$out/fig8_damping.png"
    : > "$out/ehl/fig8.jsonl"
else
    : > "$out/ehl/fig8.jsonl"
    for L in 0 10; do
        for M in 20 200; do
            run "$ehl" transient --M $M --L $L --kappa 1 --omega 5.13 --grid "$tr_grid" --lift 0.05 --t-end 10 --json |
                "$PY" -c "import json,sys; print(json.dumps(json.load(sys.stdin)))" >> "$out/ehl/fig8.jsonl"
        done
    done
    run "$PY" "$here/ehl_plot_transient.py" fig8 "$out/ehl/fig8.jsonl" "$out/fig8_damping.png"
fi

# 4. Bearing: Table 1, Figures 4-5 (contacts), 10-12 (speed sweep)
sets=(--set "contact.table=$table")
step "Table 1 (eigenfrequencies, 60 N, 0 rpm)"
run "$sim" modes "$cfg" "${sets[@]}" --set operating.shaft_speed=0 --out "$out/bearing/table1" --json > "$out/bearing/table1.json"
step "Figures 4, 5 (contact report and tables)"
mkdir -p "$out/bearing/contact"
run "$sim" contact "$cfg" "${sets[@]}" --out "$out/bearing/contact" > "$out/bearing/contact/contact_report.txt"
run "$PY" "$here/plot_tables.py" --table "$table" --contact "$out/bearing/contact" --out "$out"
step "Figures 10-12 (speed sweep, $speeds speeds)"
run "$sim" sweep "$cfg" "${sets[@]}" --set "sweep.points=$speeds" --out "$out/bearing/sweep"
dyn=()
if "$ehl" info "$table" --json | "$PY" -c 'import json, sys; sys.exit(0 if json.load(sys.stdin)["has_impedance"] else 1)'; then
    step "Figure 10 with the dynamic contact stiffness (table impedance section)"
    run "$sim" sweep "$cfg" "${sets[@]}" --set "sweep.points=$speeds" --set contact.stiffness=dynamic \
        --out "$out/bearing/sweep_dynamic"
    dyn=(--dynamic "$out/bearing/sweep_dynamic")
fi
run "$PY" "$here/plot_bearing.py" "$out/bearing/sweep" --out "$out" "${dyn[@]}"

# 5. Table 2 and Figure 13: transient bearing, 100 N, c = 100 N s/m per contact
step "Table 2, Figure 13 (Newmark, random force, mobility)"
run "$sim" transient "$cfg" "${sets[@]}" --set operating.axial_load=100 --set contact.damping=fixed \
    --set contact.damping_value=100 --set transient.store=modal --out "$out/bearing/table2" --json > "$out/bearing/table2.json"
run "$PY" "$here/plot_transient.py" "$out/bearing/table2" --out "$out/bearing/table2"
cp "$out/bearing/table2/mobility_tilting.png" "$out/fig13_mobility_tilting.png"

# 6. Report
step "report"
now=$(date +%s)
timing[-1]="${timing[-1]}:$((now - step_start))"
printf '%s\n' "${timing[@]}" > "$out/timings.txt"
run "$PY" "$here/paper_report.py" "$out" --quick "$quick" --total-s "$((now - start))" --table "$table"
echo "reproduce_paper: $out/report.md ($((now - start)) s)" >&2
