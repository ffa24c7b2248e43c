#!/usr/bin/env bash
# Refreshes the figures shown in README.md (scripts/readme_figures/) from a fresh quickstart run.
# usage: scripts/update_readme_figures.sh   (no arguments; runs scripts/quickstart.sh)
set -euo pipefail
case "${1:-}" in -h | --help) awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"; exit 0 ;; esac
cd "$(dirname "$0")/.."
./scripts/quickstart.sh > /dev/null
mkdir -p scripts/readme_figures
cp results/6202/fig10_frequency_ratio.png results/6202/fig11_contact_angle.png scripts/readme_figures/
echo "update_readme_figures: copied Figures 10 (static and dynamic contact stiffness) and 11 into scripts/readme_figures/"
