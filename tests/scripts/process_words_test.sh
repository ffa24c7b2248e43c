#!/usr/bin/env bash
# The repository speaks of itself only (CTest label unit): no file may cite an issue or item by number
# (in any letter case), a numbered rule of design or the notes file kept outside the repository, since a
# user who clones the project cannot open any of them. Searches every tracked file with git grep (binary
# files included), or, when the source tree is not a git checkout, every file under it with grep -r (build/
# and .git/ left out); the pages docs/history* and this script are not searched. Fails listing the hits.
# usage: process_words_test.sh [source dir]   (default: the tree holding this script)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
src="$(cd "${1:-$here/../..}" && pwd)"
self=tests/scripts/process_words_test.sh
# The pattern is written with bracket expressions so that this file does not match it.
pattern='issue [0-9]|item [0-9]|design [r]ule|NOTES[.]md'
fail() { echo "FAIL process_words_test: $*" >&2; exit 1; }

[ -f "$src/CMakeLists.txt" ] && [ -f "$src/$self" ] || fail "$src is not the project's source tree"
# the pattern must catch what it is meant to catch, and not the words alone
n=7 rule=rule md=md
for s in "see issue $n" "Issue $n: the target" "item $n of the list" "design $rule $n" "as in NOTES.$md"; do
    grep -qiE -- "$pattern" <<< "$s" || fail "the pattern misses '$s'"
done
for s in "an open issue" "items of a list" "a design choice" "the notes of a page" "NOTES_md"; do
    ! grep -qiE -- "$pattern" <<< "$s" || fail "the pattern flags '$s'"
done

cd "$src"
if [ -e .git ] && command -v git > /dev/null && git rev-parse --is-inside-work-tree > /dev/null 2>&1; then
    how="git grep over the tracked files"
    rc=0
    hits="$(git -c color.grep=false -c core.quotePath=false grep -niE -- "$pattern" -- . \
        ':(exclude,glob)docs/history*' ':(exclude,glob)docs/history*/**' ":(exclude)$self")" || rc=$?
else
    how="grep -r over the source tree (not a git checkout)"
    rc=0
    files="$(grep -rliE --exclude-dir=.git --exclude-dir=build -- "$pattern" .)" || rc=$?
    [ $rc -le 1 ] || fail "$how failed (exit code $rc)"
    files="$(sed 's|^\./||' <<< "$files" | grep -vE "^(docs/history|$self\$)" | sort || true)"
    hits=""
    while IFS= read -r f; do
        [ -n "$f" ] || continue
        if grep -qiIE -- "$pattern" "$f"; then
            hits+="$(grep -niHIE -- "$pattern" "$f")"$'\n'
        else
            hits+="Binary file $f matches"$'\n'
        fi
    done <<< "$files"
    hits="${hits%$'\n'}"
fi
[ $rc -le 1 ] || fail "$how failed (exit code $rc)"
if [ -n "$hits" ]; then
    echo "$hits"
    fail "$(grep -c . <<< "$hits") line(s) found by $how cite issue, item or rule numbers or the notes" \
        "file outside the repository: say what the thing is instead (the conventions and corrected" \
        "equations are in docs/physics_conventions.md)"
fi
echo "process_words_test: no process words ($how)"
