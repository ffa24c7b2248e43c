#!/usr/bin/env bash
# Bearing benchmark: wall and CPU time of the bearing_sim commands behind docs/performance.md's
# bearing timings, each run REPEATS times on the reference config:
#   static          bearing_sim static (60 N, 0 rpm, table law; includes mesh + FE + CMS build)
#   modes           bearing_sim modes (static equilibrium + eigen-analysis)
#   sweep fit 25    bearing_sim sweep, contact.model = ehl-fit, sweep.points = 25
#   sweep table 60  bearing_sim sweep, table law, sweep.points = 60 (target <= 2 s)
#   transient       bearing_sim transient, 0.5 s of bearing time at 200 kHz, all outputs written
# Wall and CPU (user + sys) times come from /usr/bin/time; besides them the table gives what the programs
# report themselves: the outer-ring build ("outer ring built in"), the sweep's time per speed point
# (3 equilibria + 2 eigen-analyses, sum of the points' wall_s over the points), the Newmark integration
# time of the transient and the size of the outputs written. Prints machine, date and load average before
# and after (wall and CPU differ when other jobs share the cores). Outputs go to a temporary directory,
# removed at exit.
set -euo pipefail

usage() {
    cat <<'EOF'
usage: scripts/bench_bearing.sh [-n REPEATS] [-b BUILD_DIR] [-c CONFIG] [--no-transient] [-h|--help]
  -n, --repeat N     runs per case (default 3); the table shows the minimum and the median
  -b, --build DIR    build directory holding bearing_sim/bearing_sim (default build/release)
  -c, --config FILE  bearing config (default configs/6202.toml)
  --no-transient     skip the transient case (about 15 s per run)
  -h, --help         this text
Run on an otherwise idle machine (load average < 1); the script only reads the config.
EOF
}

repeat=3
build=build/release
config=configs/6202.toml
transient=1
while [ $# -gt 0 ]; do
    case "$1" in
    -n | --repeat) repeat="${2:?--repeat needs a value}"; shift 2 ;;
    -b | --build) build="${2:?--build needs a value}"; shift 2 ;;
    -c | --config) config="${2:?--config needs a value}"; shift 2 ;;
    --no-transient) transient=0; shift ;;
    -h | --help) usage; exit 0 ;;
    *) echo "bench_bearing: unknown argument '$1'" >&2; usage >&2; exit 2 ;;
    esac
done
case "$repeat" in '' | *[!0-9]* | 0) echo "bench_bearing: --repeat must be a positive integer, got '$repeat'" >&2; exit 2 ;; esac

cd "$(dirname "$0")/.."
sim="$build/bearing_sim/bearing_sim"
[ -x "$sim" ] || { echo "bench_bearing: $sim not built (scripts/build.sh release)" >&2; exit 1; }
[ -x /usr/bin/time ] || { echo "bench_bearing: /usr/bin/time is missing (Debian package 'time')" >&2; exit 1; }
[ -f "$config" ] || { echo "bench_bearing: config $config does not exist" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

echo "machine: $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores; $(uname -sr)"
echo "date: $(date -Is); load average: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "binary: $sim ($("$sim" --version 2>/dev/null | head -1 || echo 'version unknown')); config: $config; repeats: $repeat"

# run NAME ARGS...: REPEATS timed runs; per run one line "wall cpu" in $work/NAME.times, the --json output
# in $work/NAME.<i>.json and stderr in $work/NAME.<i>.log
run() {
    local name=$1
    shift
    for i in $(seq 1 "$repeat"); do
        /usr/bin/time -f '%e %U %S' -o "$work/$name.time" \
            "$sim" "$@" --out "$work/out_$name" --json > "$work/$name.$i.json" 2> "$work/$name.$i.log" || {
            echo "bench_bearing: '$name' failed (run $i); its stderr:" >&2
            cat "$work/$name.$i.log" >&2
            exit 1
        }
        awk '{ printf "%s %.3f\n", $1, $2 + $3 }' "$work/$name.time" >> "$work/$name.times"
        du -sk "$work/out_$name" | cut -f1 > "$work/$name.kib"
        rm -rf "$work/out_$name"
    done
}

run static static "$config"
run modes modes "$config"
run sweep_fit25 sweep "$config" --set contact.model=ehl-fit --set sweep.points=25
run sweep_table60 sweep "$config" --set sweep.points=60
if [ "$transient" -eq 1 ]; then run transient transient "$config"; fi

/usr/bin/python3 - "$work" "$repeat" <<'PY'
import json, re, statistics, sys
work, repeat = sys.argv[1], int(sys.argv[2])
cases = [("static", "static, 60 N, 0 rpm"), ("modes", "modes (equilibrium + eigen)"),
         ("sweep_fit25", "sweep, ehl-fit, 25 speeds"), ("sweep_table60", "sweep, ehl-table, 60 speeds"),
         ("transient", "transient, 0.5 s at 200 kHz")]
print()
print("| case | wall min [s] | wall median [s] | CPU median [s] | reported by the program (median) |")
print("|---|---|---|---|---|")
for name, text in cases:
    try:
        times = [tuple(map(float, l.split())) for l in open(f"{work}/{name}.times")]
    except FileNotFoundError:
        continue
    wall = [t[0] for t in times]
    cpu = [t[1] for t in times]
    notes = []
    ring = []
    for i in range(1, repeat + 1):
        m = re.search(r"outer ring built in ([0-9.eE+-]+) s", open(f"{work}/{name}.{i}.log").read())
        if m:
            ring.append(float(m.group(1)))
    if ring:
        notes.append(f"outer ring built in {statistics.median(ring):.3f} s")
    js = [json.load(open(f"{work}/{name}.{i}.json")) for i in range(1, repeat + 1)]
    if "sweep" in js[0]:
        n = len(js[0]["sweep"]["points"])
        per = statistics.median(j["sweep"]["wall_s"] for j in js) / n
        notes.append(f"{1e3 * per:.1f} ms per speed point ({n} points; "
                     f"{1e3 * statistics.median(wall) / n:.1f} ms per point from the wall clock)")
    if "newmark" in js[0]:
        nm = [j["newmark"] for j in js]
        notes.append(f"Newmark {statistics.median(x['wall_s'] for x in nm):.2f} s for {nm[0]['steps']} steps "
                     f"({statistics.median(x['steps_per_s'] for x in nm):.0f} steps/s)")
    notes.append(f"{int(open(f'{work}/{name}.kib').read()) / 1024:.1f} MiB written")
    print(f"| {text} | {min(wall):.3f} | {statistics.median(wall):.3f} | {statistics.median(cpu):.3f} | "
          f"{'; '.join(notes)} |")
PY
echo
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
