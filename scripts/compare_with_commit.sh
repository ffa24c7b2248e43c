#!/usr/bin/env bash
# Checks that a change of the code left the results alone: builds an earlier commit in a temporary git
# worktree, runs scripts/quickstart.sh and scripts/reproduce_paper.sh --quick there and in this tree
# (each with its own scripts and executables), and compares the two result trees number by number with
# scripts/compare_results.py (provenance lines, wall-clock times and absolute paths excepted).
#
# usage: scripts/compare_with_commit.sh REF [--renames FILE] [--rtol R] [--work DIR] [--keep]
#   REF             the commit (or branch, tag) to compare with, e.g. HEAD~3
#   --renames FILE  JSON object {"old name": "new name"} of output fields renamed on purpose since REF
#                   (passed to compare_results.py)
#   --rtol R        relative tolerance of the comparison (default 1e-9)
#   --work DIR      where REF's worktree and the result trees go (default: a new directory under /tmp)
#   --keep          keep REF's worktree and build afterwards (default: removed; the result trees stay)
# Takes about two builds and two quickstart + quick paper runs (15-20 minutes on 2 cores). Exit code 0
# when both comparisons find no difference, 1 otherwise.
set -euo pipefail
case "${1:-}" in -h | --help | "") awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"
    [ -n "${1:-}" ] && exit 0 || exit 2 ;;
esac
root="$(cd "$(dirname "$0")/.." && pwd)"
ref="$1"; shift
renames=() rtol=1e-9 work="" keep=0
while [ $# -gt 0 ]; do
    case "$1" in
        --renames) renames=(--renames "$(cd "$(dirname "$2")" && pwd)/$(basename "$2")"); shift ;;
        --rtol) rtol="$2"; shift ;;
        --work) work="$2"; shift ;;
        --keep) keep=1 ;;
        *) echo "compare_with_commit: unknown argument '$1' (see --help)" >&2; exit 2 ;;
    esac
    shift
done
commit="$(git -C "$root" rev-parse --verify "$ref^{commit}")" || { echo "compare_with_commit: '$ref' is no commit" >&2; exit 2; }
[ -n "$work" ] || work="$(mktemp -d /tmp/compare_with_commit.XXXXXX)"
mkdir -p "$work"
work="$(cd "$work" && pwd)"
tree="$work/ref_tree"
echo "compare_with_commit: $ref = ${commit:0:12} against $(git -C "$root" rev-parse --short=12 HEAD) (+ uncommitted changes); work in $work"
git -C "$root" worktree add --detach "$tree" "$commit" > /dev/null
cleanup() { [ $keep = 1 ] || { git -C "$root" worktree remove --force "$tree" > /dev/null 2>&1 || true; }; }
trap cleanup EXIT

run_tree() { # <source tree> <label>: quickstart and the quick paper reproduction of one tree
    local dir="$1" label="$2"
    echo "== $label: quickstart (log $work/$label.quickstart.log)"
    (cd "$dir" && ./scripts/quickstart.sh) > "$work/$label.quickstart.log" 2>&1 || {
        tail -n 20 "$work/$label.quickstart.log"; echo "compare_with_commit: quickstart of $label failed" >&2; exit 1; }
    rm -rf "$work/$label"
    mkdir -p "$work/$label"
    cp -a "$dir/results/6202" "$work/$label/quickstart"
    echo "== $label: reproduce_paper.sh --quick"
    (cd "$dir" && ./scripts/reproduce_paper.sh --quick --out "$work/$label/paper_quick") > "$work/$label.paper.log" 2>&1 || {
        tail -n 20 "$work/$label.paper.log"; echo "compare_with_commit: reproduce_paper of $label failed" >&2; exit 1; }
}
run_tree "$tree" reference
run_tree "$root" candidate

status=0
for part in quickstart paper_quick; do
    echo "== compare $part"
    /usr/bin/python3 "$root/scripts/compare_results.py" "$work/reference/$part" "$work/candidate/$part" \
        --rtol "$rtol" "${renames[@]}" --same-path "$tree=$root" \
        --same-path "$work/reference=$work/candidate" || status=1
done
[ $status = 0 ] && echo "compare_with_commit: same results as ${commit:0:12}" ||
    echo "compare_with_commit: results differ from ${commit:0:12} (listed above)"
exit $status
