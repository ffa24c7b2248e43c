#!/usr/bin/env bash
# Impedance section of the sweep and the table commands (CTest label mpi; about 15 s on 2 cores):
# 1. `sweep --impedance-from T --retry-failed impedance`: a tiny impedance table (33^2, 2 M x 1 L x kappa 1,
#    w = 1, 2; 2 MPI ranks) is edited with h5py into a "failed" table and resealed: one impedance job marked
#    max_cycles (with a failures line), one flagged, one converged job's k altered (only a reused value
#    keeps the alteration), one stiffness case marked max_cycles. Without --retry-failed every job and its
#    failure reason is taken over as it is; with --retry-failed impedance exactly the failed impedance job
#    is recomputed (bit-identical to the original run) and everything else, the flagged job, the altered
#    value and the stiffness failure included, is reused bit-identically; --retry-failed stiffness
#    recomputes only the stiffness failure, --retry-failed all both.
# 2. `ehl_tables info` (text and --json) on the shipped table configs/tables/ehl_default.h5 (read only)
#    and on the edited table: the impedance summary (w axis, A, grid, per kappa the (L, M) cases, those
#    with all w converged, with a failed w, and the k(w_max)/k(0) range) against h5py.
# 3. `ehl_tables lookup --w`: k(w)/k(0) and C(w) on the shipped table at a node (M, L, kappa) equal the
#    h5py values (text to its printed digits, --json to 1e-12), linear in w between the w nodes, clamped
#    and flagged above the last; off the M nodes between the bracketing nodes' values. Not covered states
#    and a table without an impedance section fail with a clear message and a non-zero exit.
# usage: sweep_impedance_cli_test.sh <ehl_tables> <workdir>
set -euo pipefail
exe="$1"
work="$2"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
shipped="$here/../../../configs/tables/ehl_default.h5"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
rm -rf "$work"
mkdir -p "$work"
test -f "$shipped" || { echo "no shipped table $shipped"; exit 1; }
fail() {
    echo "FAILED: $*"
    exit 1
}
# expect_error <what> <text the message must contain> <command...>: the command fails (non-zero exit),
# prints nothing on stdout and names the problem on stderr
expect_error() {
    local what="$1" text="$2"
    shift 2
    set +e
    "$@" > "$work/err.out" 2> "$work/err.log"
    local rc=$?
    set -e
    cat "$work/err.log"
    test $rc -ne 0 || fail "$what: exit code 0"
    test ! -s "$work/err.out" || fail "$what: printed on stdout: $(cat "$work/err.out")"
    grep -qF -- "$text" "$work/err.log" || fail "$what: the message does not contain '$text'"
}

cat > "$work/imp.toml" <<'TOML'
[axes]
M = [10.0, 20.0]
L = [10.0]
kappa = [1.0]
[solver]
grid = 33
[impedance]
enabled = true
w = [1.0, 2.0]
kappa = [1.0]
TOML

echo "== impedance table, 2 ranks"
mpirun -n 2 "$exe" sweep "$work/imp.toml" --out "$work/base.h5"

echo "== the 'failed' table: base.h5 edited with h5py and resealed"
cp "$work/base.h5" "$work/failed.h5"
/usr/bin/python3 - "$work/failed.h5" <<'PY'
import sys, h5py, numpy as np
path = sys.argv[1]
with h5py.File(path, "r+") as f:
    z = f["/impedance"]
    if list(z["w"][()]) != [0.0, 1.0, 2.0] or z["status"].shape != (1, 1, 2, 3):
        sys.exit(f"unexpected impedance axes: w {z['w'][()]}, shape {z['status'].shape}")
    if not (z["status"][()] == 0).all() or not (f["/stiffness/status"][()] == 0).all():
        sys.exit(f"the base table did not converge everywhere: {z['status'][()]}, {f['/stiffness/status'][()]}")
    s, k, C = z["status"][()], z["k"][()], z["C"][()]
    s[0, 0, 1, 2] = 1      # M = 20, w = 2: max_cycles, values zeroed as the runner does for failed jobs
    k[0, 0, 1, 2] = 0.0
    C[0, 0, 1, 2] = 0.0
    s[0, 0, 0, 0] = 4      # M = 10, w = 0: flagged (computed; a retry would not change its flag)
    k[0, 0, 0, 2] *= 1.001  # M = 10, w = 2: converged, altered: only reuse keeps this value
    z["status"][...] = s
    z["k"][...] = k
    z["C"][...] = C
    st = f["/stiffness/status"][()]
    st[0, 0, 0] = 1        # M = 10: a stiffness failure (--retry-failed impedance must keep it)
    f["/stiffness/status"][...] = st
    # the failure reasons (text dataset, fixed-length UTF-8 as common::hdf5 File::write_text writes it)
    text = ("M = 10, L = 10, kappa = 1: max_cycles (test: stiffness marked failed)\n"
            "impedance: M = 20, L = 10, kappa = 1: w = 2: max_cycles (test: job marked failed)\n").encode()
    meaning = f["/stiffness/failures"].attrs["meaning"]
    del f["/stiffness/failures"]
    f.create_dataset("/stiffness/failures", data=np.array(text, dtype=h5py.string_dtype("utf-8", len(text))))
    f["/stiffness/failures"].attrs["meaning"] = meaning
PY
expect_error "an edited, unsealed table" "seal" "$exe" info "$work/failed.h5"
/usr/bin/python3 - "$work/failed.h5" "$here/../../bad_inputs/tables" <<'PY'
import sys
sys.path.insert(0, sys.argv[2])
from make_tables import seal  # the seal of common/table/table_seal.cpp
seal(sys.argv[1])
PY

# compare <table> <reference> <python condition per job...>: see the heredoc
check_impedance() {
    /usr/bin/python3 - "$@" <<'PY'
import sys, h5py, numpy as np
out, base, failed, mode = sys.argv[1:5]
o, b, e = (h5py.File(p, "r") for p in (out, base, failed))
zs = lambda f, d: f["/impedance/" + d][()]
# the expected table: the edited one, with the recomputed jobs as in the original run
exp = {d: zs(e, d).copy() for d in ("k", "C", "status")}
exp_st = {d: e["/stiffness/" + d][()].copy() for d in ("status", "delta_inf", "hc", "hmin", "pmax", "residual", "wall_s")}
if mode in ("impedance", "all"):
    for d in exp:
        exp[d][0, 0, 1, 2] = zs(b, d)[0, 0, 1, 2]
if mode in ("stiffness", "all"):
    for d in ("status", "delta_inf", "hc", "hmin", "pmax", "residual"):
        exp_st[d][0, 0, 0] = b["/stiffness/" + d][()][0, 0, 0]
    exp_st["wall_s"][0, 0, 0] = o["/stiffness/wall_s"][()][0, 0, 0]  # a new run: its own wall time
for d in exp:
    if not np.array_equal(zs(o, d), exp[d]):
        sys.exit(f"{mode}: /impedance/{d} differs from the expected\n{zs(o, d)}\nexpected\n{exp[d]}")
for d in exp_st:
    if not np.array_equal(o["/stiffness/" + d][()], exp_st[d]):
        sys.exit(f"{mode}: /stiffness/{d} differs from the expected: {o['/stiffness/' + d][()]} vs {exp_st[d]}")
if not np.array_equal(zs(o, "w"), zs(b, "w")) or o["/impedance"].attrs["amplitude"] != b["/impedance"].attrs["amplitude"]:
    sys.exit(f"{mode}: w axis or amplitude differ")
# the control values, spelled out: the altered k and the flag survive, the failed job is recomputed or kept
if zs(o, "k")[0, 0, 0, 2] != zs(b, "k")[0, 0, 0, 2] * 1.001:
    sys.exit(f"{mode}: the altered converged k (M = 10, w = 2) was not reused: {zs(o, 'k')[0, 0, 0, 2]}")
if zs(o, "status")[0, 0, 0, 0] != 4:
    sys.exit(f"{mode}: the flagged job (M = 10, w = 0) was recomputed: status {zs(o, 'status')[0, 0, 0, 0]}")
retried = mode in ("impedance", "all")
if (zs(o, "status")[0, 0, 1, 2] == 0) != retried:
    sys.exit(f"{mode}: failed job (M = 20, w = 2) has status {zs(o, 'status')[0, 0, 1, 2]}")
if retried and (zs(o, "k")[0, 0, 1, 2] != zs(b, "k")[0, 0, 1, 2] or zs(o, "C")[0, 0, 1, 2] != zs(b, "C")[0, 0, 1, 2]):
    sys.exit(f"{mode}: the recomputed job differs from the original run")
fl = o["/stiffness/failures"][()].decode()
want = []
if mode not in ("stiffness", "all"):
    want.append("M = 10, L = 10, kappa = 1: max_cycles (test: stiffness marked failed)")
if not retried:
    want.append("impedance: M = 20, L = 10, kappa = 1: w = 2: max_cycles (test: job marked failed)")
want.append("impedance: M = 10, L = 10, kappa = 1: w = 0: flagged ()")
if sorted(fl.splitlines()) != sorted(want):
    sys.exit(f"{mode}: failures attribute\n{fl}expected\n" + "\n".join(want))
print(f"{mode}: as expected; impedance status {zs(o, 'status').ravel()}, stiffness status {o['/stiffness/status'][()].ravel()}")
PY
}
from=(--stiffness-from "$work/failed.h5" --impedance-from "$work/failed.h5")

echo "== without --retry-failed: everything is taken over as it is, failures and their reasons included"
"$exe" sweep "$work/imp.toml" --out "$work/kept.h5" "${from[@]}" 2>&1 | tee "$work/kept.log"
grep -q "6 of 6 impedance jobs taken from" "$work/kept.log" || fail "not all 6 impedance jobs were reused"
grep -q "8 already journaled, 0 to run" "$work/kept.log" || fail "a job was recomputed"
check_impedance "$work/kept.h5" "$work/base.h5" "$work/failed.h5" none

echo "== --retry-failed impedance: only the failed impedance job is recomputed"
"$exe" sweep "$work/imp.toml" --out "$work/retried.h5" "${from[@]}" --retry-failed impedance 2>&1 |
    tee "$work/retried.log"
grep -q "5 of 6 impedance jobs taken from" "$work/retried.log" || fail "expected 5 of the 6 impedance jobs reused"
grep -q "2 stiffness cases taken from" "$work/retried.log" || fail "the stiffness cases were not all reused"
grep -q "1 failed cases (impedance) not taken: recomputed" "$work/retried.log" ||
    fail "the failed impedance job was not the one left out"
grep -q "7 already journaled, 1 to run" "$work/retried.log" || fail "expected exactly one job to run"
check_impedance "$work/retried.h5" "$work/base.h5" "$work/failed.h5" impedance

echo "== --retry-failed stiffness with --impedance-from: the impedance failure stays"
"$exe" sweep "$work/imp.toml" --out "$work/stiff_retried.h5" "${from[@]}" --retry-failed stiffness 2>&1 |
    tee "$work/stiff_retried.log"
grep -q "6 of 6 impedance jobs taken from" "$work/stiff_retried.log" &&
    grep -q "1 failed cases (stiffness) not taken: recomputed" "$work/stiff_retried.log" ||
    fail "--retry-failed stiffness left out impedance jobs or kept the stiffness failure"
check_impedance "$work/stiff_retried.h5" "$work/base.h5" "$work/failed.h5" stiffness

echo "== --retry-failed all: both failures recomputed, the flagged job and the altered value kept"
"$exe" sweep "$work/imp.toml" --out "$work/all_retried.h5" "${from[@]}" --retry-failed all 2>&1 |
    tee "$work/all_retried.log"
grep -q "2 failed cases (all) not taken: recomputed" "$work/all_retried.log" || fail "--retry-failed all"
check_impedance "$work/all_retried.h5" "$work/base.h5" "$work/failed.h5" all

echo "== info: impedance summary of the shipped table and of the edited one, against h5py"
# check_info <table>: text and --json summaries against the table's datasets
check_info() {
    "$exe" info "$1" > "$work/info.txt"
    "$exe" info --json "$1" > "$work/info.json"
    /usr/bin/python3 - "$1" "$work/info.txt" "$work/info.json" <<'PY'
import sys, json, re, h5py, numpy as np
f = h5py.File(sys.argv[1], "r")
text = open(sys.argv[2]).read().splitlines()
j = json.load(open(sys.argv[3]))
w, k, s = f["/impedance/w"][()], f["/impedance/k"][()], f["/impedance/status"][()]
A, grid = f["/impedance"].attrs["amplitude"], int(f["/impedance"].attrs["grid"])
kappa = f["/axes/kappa"][()]
fmt = lambda v: repr(float(v)).removesuffix(".0")  # shortest round trip, as common::format_value
if "  impedance section: yes" not in text:
    sys.exit("no 'impedance section: yes' line")
head = f"  impedance k(w), C(w) at w = {', '.join(fmt(x) for x in w)} (0: steady limit), A = {A:g}, {grid}^2"
at = text.index(head) if head in text else sys.exit(f"no line\n{head}\nin\n" + "\n".join(text))
if text[at + 1].split() != ["kappa", "(L,", "M)", "cases", "all", "w", "converged", "with", "failed", "w",
                            "k(w_max)/k(0)", "range"]:
    sys.exit(f"impedance table header: {text[at + 1]}")
rows = []
for line in text[at + 2:]:
    m = re.fullmatch(r"\s*(\S+)\s+(\d+)\s+(\d+)\s+(\d+)\s+(?:(\S+) - (\S+)|-)", line)
    if not m:
        break
    rows.append(m.groups())
want = []
for ik, kp in enumerate(kappa):
    sk = s[ik]                                    # (L, M, w)
    computed = (sk != -1).any(axis=2)
    if not computed.any():
        continue
    all_ok = computed & (sk == 0).all(axis=2)
    bad = ((sk != -1) & (sk != 0)).any(axis=2)
    both = (sk[..., 0] == 0) & (sk[..., -1] == 0)
    r = k[ik][..., -1][both] / k[ik][..., 0][both]
    want.append((kp, computed.sum(), all_ok.sum(), bad.sum(), (r.min(), r.max()) if r.size else None))
if len(rows) != len(want):
    sys.exit(f"{len(rows)} impedance rows printed, {len(want)} kappa values have impedance jobs:\n{rows}")
for got, (kp, n, ok, bad, rng) in zip(rows, want):
    if abs(float(got[0]) - kp) > 1e-4 * kp or [int(x) for x in got[1:4]] != [n, ok, bad]:
        sys.exit(f"kappa {kp}: printed {got}, expected cases {n}, all converged {ok}, with failed w {bad}")
    if rng is None:
        if got[4] is not None:
            sys.exit(f"kappa {kp}: range printed {got[4:]}, but no case has both end nodes converged")
    elif got[4] is None or abs(float(got[4]) / rng[0] - 1) > 1e-12 or abs(float(got[5]) / rng[1] - 1) > 1e-12:
        sys.exit(f"kappa {kp}: k(w_max)/k(0) range printed {got[4:]}, h5py {rng}")
zj = j.get("impedance")
if not j["has_impedance"] or zj is None or zj["w"] != list(w) or zj["amplitude"] != A or zj["grid"] != grid:
    sys.exit(f"--json impedance: {zj}")
if zj["computed"] != int((s != -1).sum()) or zj["converged"] != int((s == 0).sum()):
    sys.exit(f"--json impedance counts {zj['computed']}, {zj['converged']}: h5py {(s != -1).sum()}, {(s == 0).sum()}")
print(f"info {sys.argv[1]}: {len(rows)} impedance rows and the --json summary match h5py:", *rows, sep="\n  ")
PY
}
check_info "$shipped"
check_info "$work/failed.h5"
check_info "$work/retried.h5"
"$exe" info "$work/base.h5" | grep -q "impedance section: yes" || fail "info base.h5"

echo "== lookup --w on the shipped table, against h5py"
/usr/bin/python3 - "$shipped" > "$work/node.txt" <<'PY'
import sys, h5py
f = h5py.File(sys.argv[1], "r")
M = f["/axes/M"][()]
print(repr(float(M[10])), repr(float(M[11])))  # 79.37 and 104.6: inside the impedance M range 34.6-240
PY
read -r M10 M11 < "$work/node.txt"
"$exe" lookup "$shipped" --M "$M10" --L 15 --kappa 0.11 --w 0.5,1 | tee "$work/lookup.txt"
"$exe" lookup "$shipped" --M "$M10" --L 15 --kappa 0.11 --w 0.5,0.75,1,3,4 --json > "$work/lookup.json"
"$exe" lookup "$shipped" --M 90 --L 15 --kappa 0.11 --w 1 --json > "$work/lookup_off.json"
/usr/bin/python3 - "$shipped" "$work/lookup.txt" "$work/lookup.json" "$work/lookup_off.json" "$M10" "$M11" <<'PY'
import sys, json, re, h5py, numpy as np
f = h5py.File(sys.argv[1], "r")
text = open(sys.argv[2]).read()
j = json.load(open(sys.argv[3]))
off = json.load(open(sys.argv[4]))
M10, M11 = float(sys.argv[5]), float(sys.argv[6])
M, L, K, w = (f[p][()] for p in ("/axes/M", "/axes/L", "/axes/kappa", "/impedance/w"))
ik, iL = int(np.argmin(abs(K - 0.11))), int(np.argmin(abs(L - 15)))
iM = int(np.argmin(abs(M - M10)))
if M[iM] != M10 or K[ik] != 0.11 or L[iL] != 15:
    sys.exit("node lookup")
k, C, s = (f["/impedance/" + d][()][ik, iL] for d in ("k", "C", "status"))  # (M, w)
if not (s[iM] == 0).all() or not (s[iM + 1] == 0).all():
    sys.exit(f"the shipped table's jobs at the node are not converged: {s[iM]}")
iw = {x: int(np.flatnonzero(w == x)[0]) for x in (0.5, 1.0, 3.0)}
ratio = lambda x, m=iM: k[m, iw[x]] / k[m, 0]
Cw = lambda x, m=iM: C[m, iw[x]]
# text: "  w = 0.5: k(w)/k(0) = %.6g, C(w) = <shortest round trip>"
lines = re.findall(r"^  w = (\S+): k\(w\)/k\(0\) = (\S+), C\(w\) = ([^,\s]+)$", text, re.M)
if [x[0] for x in lines] != ["0.5", "1"]:
    sys.exit(f"lookup text: expected the lines w = 0.5 and w = 1 without flags, got {lines}\n{text}")
for x, (_, r, c) in zip((0.5, 1.0), lines):
    if abs(float(r) / ratio(x) - 1) > 5e-6 or abs(float(c) / Cw(x) - 1) > 1e-12:
        sys.exit(f"w = {x}: printed k/k0 {r}, C {c}; h5py {ratio(x)}, {Cw(x)}")
# --json: the same at full precision, linear between the nodes 0.5 and 1, clamped above 3
imp = j["impedance"]
if [e["w"] for e in imp] != [0.5, 0.75, 1.0, 3.0, 4.0]:
    sys.exit(f"json w: {imp}")
expect = [(ratio(0.5), Cw(0.5)), (0.5 * (ratio(0.5) + ratio(1.0)), 0.5 * (Cw(0.5) + Cw(1.0))),
          (ratio(1.0), Cw(1.0)), (ratio(3.0), Cw(3.0)), (ratio(3.0), Cw(3.0))]
for e, (r, c) in zip(imp, expect):
    if not e["has_C"] or abs(e["k_ratio"] / r - 1) > 1e-12 or abs(e["C"] / c - 1) > 1e-12:
        sys.exit(f"json w = {e['w']}: k/k0 {e['k_ratio']}, C {e['C']}; expected {r}, {c}")
if [e["flags"] != 0 for e in imp] != [False, False, False, False, True]:
    sys.exit(f"json flags: only w = 4 (above the last node) is clamped: {[e['flags'] for e in imp]}")
if not (1.0 < imp[2]["k_ratio"] < imp[3]["k_ratio"]):
    sys.exit("k(w)/k(0) does not rise from 1 over w = 1 ... 3 at this node")
# off the M nodes (90 between 79.4 and 104.6, at the L and kappa nodes): between the bracketing values
e = off["impedance"][0]
for name, v, a, b in (("k/k0", e["k_ratio"], ratio(1.0), ratio(1.0, iM + 1)), ("C", e["C"], Cw(1.0), Cw(1.0, iM + 1))):
    if not (min(a, b) < v < max(a, b)):
        sys.exit(f"M = 90, w = 1: {name} = {v} not between the nodes' {a} and {b}")
print(f"lookup matches h5py at (M {M10}, L 15, kappa 0.11): k/k0 {ratio(0.5)}, {ratio(1.0)}; C {Cw(0.5)}, {Cw(1.0)}")
PY

echo "== lookup --w where the table has no impedance values: clear errors, non-zero exit"
expect_error "kappa without impedance jobs" "impedance section does not cover M = 79.37" \
    "$exe" lookup "$shipped" --M 79.37 --L 15 --kappa 1 --w 0.5,1
expect_error "L outside the impedance L range" "does not cover M = 79.37, L = 2.5, kappa = 0.11" \
    "$exe" lookup "$shipped" --M 79.37 --L 2.5 --kappa 0.11 --w 1
sed '/^\[impedance\]/,$d' "$work/imp.toml" > "$work/stiff.toml"
"$exe" sweep "$work/stiff.toml" --out "$work/stiff.h5"
"$exe" info "$work/stiff.h5" | grep -q "impedance section: no" || fail "info of a table without impedance"
"$exe" lookup "$work/stiff.h5" --M 15 --L 10 --kappa 1 > "$work/lookup_stiff.txt" || fail "lookup without --w"
grep -q "Delta_inf = " "$work/lookup_stiff.txt" && ! grep -q "k(w)/k(0)" "$work/lookup_stiff.txt" ||
    fail "lookup without --w: $(cat "$work/lookup_stiff.txt")"
expect_error "a table without an impedance section" "--w: the table $work/stiff.h5 has no impedance section" \
    "$exe" lookup "$work/stiff.h5" --M 15 --L 10 --kappa 1 --w 0.5,1
expect_error "the same with --json" "has no impedance section" \
    "$exe" lookup "$work/stiff.h5" --M 15 --L 10 --kappa 1 --w 1 --json
echo "sweep_impedance_cli_test: passed"
