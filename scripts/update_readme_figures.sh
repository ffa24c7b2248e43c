#!/usr/bin/env bash
# Refreshes the figures shown in README.md (scripts/readme_figures/) from a fresh quickstart run.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/quickstart.sh > /dev/null
mkdir -p scripts/readme_figures
cp results/6202/fig10_frequency_ratio.png results/6202/fig11_contact_angle.png scripts/readme_figures/
echo "update_readme_figures: copied Figures 10 (static and dynamic contact stiffness) and 11 into scripts/readme_figures/"
