#!/usr/bin/env bash
# Newcomer's first command: installs the dependencies, builds the release preset and runs bearing_sim on
# the reference 6202 bearing (configs/6202.toml):
#   bearing_sim run      the analyses of the config's [analysis] section: static equilibrium,
#                        eigenfrequencies (Table 1) and the speed sweep (Figures 10-12, with plots)
#   bearing_sim sweep    the same sweep with the contacts' dynamic stiffness k(w) (dashed in Figure 10),
#                        and twice with the table's contact damping: modal damping vs speed with constant
#                        contact dampers and with C(w) at each mode's frequency
#   bearing_sim contact  the rigid-ring contact report
# Results go to results/6202/.
# usage: scripts/quickstart.sh   (no arguments)
set -euo pipefail
case "${1:-}" in -h | --help) awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"; exit 0 ;; esac
cd "$(dirname "$0")/.."
./scripts/install_deps.sh
./scripts/build.sh release
out=results/6202
sim=./build/release/bearing_sim/bearing_sim
$sim run configs/6202.toml --out "$out"
echo
# the same speed sweep with each mode at its own frequency and the contacts' dynamic stiffness k(w)
$sim sweep configs/6202.toml --set contact.stiffness=dynamic --out "$out/dynamic" > "$out/dynamic.log" 2>&1 || {
    cat "$out/dynamic.log"; exit 1; }
# modal damping vs speed with the table's contact damping: constant dampers and C(w) at each mode's frequency
for md in constant dynamic; do
    $sim sweep configs/6202.toml --set contact.damping=table --set analysis.modal_damping=$md \
        --out "$out/damping/$md" > "$out/damping_$md.log" 2>&1 || { cat "$out/damping_$md.log"; exit 1; }
done
echo
mkdir -p "$out/contact"
$sim contact configs/6202.toml --out "$out/contact" > "$out/contact/contact_report.txt" 2>&1 || {
    cat "$out/contact/contact_report.txt"; exit 1; }
/usr/bin/python3 scripts/plot_bearing.py "$out" --dynamic "$out/dynamic"
/usr/bin/python3 scripts/plot_bearing.py "$out/damping/dynamic" --damping "$out/damping/constant" --out "$out/damping"
echo
echo "quickstart: results are in $(pwd)/$out"
echo "  static.csv/.h5, modes.csv/.h5, sweep.csv/.h5, fig10-12 PNGs, contact/ (rigid-ring contact report),"
echo "  dynamic/ (the sweep with the contacts' dynamic stiffness, dashed in fig10),"
echo "  damping/ (modal damping vs speed with the table's contact damping: damping/modal_damping.png)"
