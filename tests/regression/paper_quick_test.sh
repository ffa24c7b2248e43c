#!/usr/bin/env bash
# CTest Paper.QuickRegression (label regression): runs scripts/reproduce_paper.sh --quick on the built
# executables and checks its key numbers against the golden values with their tolerances.
# usage: paper_quick_test.sh <build dir> <work dir>
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
rm -rf "$2"
"$root/scripts/reproduce_paper.sh" --quick --build "$1" --out "$2"
for f in report.md key_numbers.json fig3_pressure_film.png fig4_delta_inf.png fig5_stiffness.png fig6_film_modulations.png \
         fig7_transient_response.png fig8_damping.png fig10_frequency_ratio.png fig11_contact_angle.png \
         fig12_contact_force.png fig13_mobility_tilting.png; do
    test -s "$2/$f" || { echo "paper_quick_test: $f missing from $2"; exit 1; }
done
/usr/bin/python3 "$here/check_paper.py" "$2/key_numbers.json" "$here/paper_golden.json"
