#!/usr/bin/env bash
# Example SLURM job for an EHL table sweep. Submit with
#   sbatch scripts/slurm_sweep.sh configs/sweep_default.toml /scratch/$USER/ehl_default.h5
# A job killed by the scheduler (time limit, preemption) loses only the cases in flight: the script
# resumes automatically when the table's journal exists, so resubmitting the same command continues.
#SBATCH --job-name=ehl-sweep
#SBATCH --ntasks=64
#SBATCH --cpus-per-task=1
#SBATCH --time=04:00:00
#SBATCH --output=ehl-sweep-%j.log
#SBATCH --requeue
set -euo pipefail
case "${1:-}" in -h | --help) awk 'NR > 1 && /^#SBATCH/ { exit } NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"; exit 0 ;; esac
config="${1:?usage: slurm_sweep.sh <sweep.toml> <table.h5>}"
table="${2:?usage: slurm_sweep.sh <sweep.toml> <table.h5>}"
exe="${EHL_TABLES:-$(dirname "$0")/../build/release/ehl_tables/ehl_tables}"
resume=()
if [ -d "${table}.journal" ]; then
    resume=(--resume)
    echo "journal ${table}.journal found: resuming"
fi
# The journal directory must be on a file system shared by all nodes (it is next to the table).
srun --mpi=pmix "$exe" sweep "$config" --out "$table" "${resume[@]}"
"$exe" info "$table"
