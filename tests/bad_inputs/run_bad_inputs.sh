#!/usr/bin/env bash
# Runs every malformed input of this folder and checks that each one fails cleanly: non-zero exit, a
# message that names the key (and the file position for config errors, as in the `expect` line), and no
# output left behind. usage: run_bad_inputs.sh <bearing_sim> <ehl_tables> <workdir>
set -uo pipefail
bearing_sim="$1"
ehl_tables="$2"
work="$3"
dir="$(cd "$(dirname "$0")" && pwd)"
rm -rf "$work"
mkdir -p "$work/out"
pass=0
fail=0
check() { # name, output path, expect, command...
    local name="$1" out="$2" expect="$3"
    shift 3
    local log="$work/$name.log"
    "$@" > "$log" 2>&1
    local rc=$?
    local why=""
    if [ $rc -eq 0 ]; then why="exit code 0"; fi
    if ! grep -Eq -- "$expect" "$log"; then why="${why:+$why; }message does not match /$expect/"; fi
    if [ -n "$out" ] && [ -e "$out" ] && [ -n "$(find "$out" -mindepth 0 -type f 2>/dev/null)" ]; then
        why="${why:+$why; }output left behind: $(find "$out" -type f | head -3 | tr '\n' ' ')"
    fi
    if [ -n "$out" ] && [ -e "$out.journal" ]; then why="${why:+$why; }journal left behind"; fi
    if [ -n "$why" ]; then
        echo "FAIL $name: $why"
        sed 's/^/    | /' "$log" | head -8
        fail=$((fail + 1))
    else
        pass=$((pass + 1))
    fi
}
field() { sed -n "s/^# $1: //p" "$2" | head -1; }
for f in "$dir"/bearing/*.toml; do
    name="bearing_$(basename "$f" .toml)"
    cmd=$(field command "$f")
    sub=${cmd#bearing_sim }
    out="$work/out/$name"
    check "$name" "$out" "$(field expect "$f")" "$bearing_sim" $sub "$f" --out "$out"
done
for f in "$dir"/sweep/*.toml; do
    name="sweep_$(basename "$f" .toml)"
    out="$work/out/$name/table.h5"
    mkdir -p "$work/out/$name"
    check "$name" "$out" "$(field expect "$f")" "$ehl_tables" sweep "$f" --out "$out"
done
while IFS='|' read -r name cmd expect; do
    name=$(echo "$name" | xargs)
    case "$name" in ''|'#'*) continue ;; esac
    out="$work/out/$name.out"
    cmd=${cmd//@BEARING_SIM@/$bearing_sim}
    cmd=${cmd//@EHL_TABLES@/$ehl_tables}
    cmd=${cmd//@DIR@/$dir}
    cmd=${cmd//@OUT@/$out}
    expect=$(echo "$expect" | sed 's/^ *//; s/ *$//')
    # shellcheck disable=SC2086
    check "$name" "$out" "$expect" $cmd
done < "$dir/commands.txt"
echo "bad inputs: $pass passed, $fail failed, $((pass + fail)) tried"
[ $fail -eq 0 ]
