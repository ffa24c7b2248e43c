#!/usr/bin/env bash
# Outputs of `ehl_tables solve` (CTest label unit): a 33^2 solve with --json --out must print every JSON key
# of the spec and write P, H (grid x grid), X, Y (grid) and every input as HDF5 attributes; the same inputs
# from --config case.toml (plus a --set override that keeps the default) must give the same delta_inf and
# record the config path and the override; scripts/ehl_plot_case.py with one argument writes case.png.
# usage: solve_outputs_test.sh <ehl_tables> <workdir>
set -euo pipefail
exe="$1"
work="$2"
here="$(cd "$(dirname "$0")" && pwd)"
PY=/usr/bin/python3
rm -rf "$work"
mkdir -p "$work"
args=(--M 100 --L 5 --kappa 1 --grid 33)
echo "== flags: ehl_tables solve ${args[*]} --json --out flags.h5"
"$exe" solve "${args[@]}" --json --out "$work/flags.h5" > "$work/flags.json"
cat > "$work/case.toml" <<'TOML'
M = 100.0
L = 5.0
kappa = 1.0
grid = 33
TOML
echo "== config: ehl_tables solve --config case.toml --set solver.max_cycles=40 --json --out config.h5"
"$exe" solve --config "$work/case.toml" --set solver.max_cycles=40 --json --out "$work/config.h5" \
    > "$work/config.json"
"$PY" - "$work" <<'PY'
import json, sys
import h5py
import numpy as np

work = sys.argv[1]
errors = []


def check(cond, what):
    if not cond:
        errors.append(what)


spec = ["M", "L", "kappa", "grid", "delta_inf", "hc", "hmin", "hc_moes", "hmin_moes", "pmax", "converged",
        "residual", "force_error", "cycles", "wall_s"]
inputs = {"M": 100.0, "L": 5.0, "kappa": 1.0, "grid": 33, "viscosity": "roelands",
          "density": "dowson-higginson", "alpha_ref": 2.2e-8, "max_cycles": 40}
# every input that determines the result: HDF5 attribute and JSON key
input_keys = list(inputs) + ["z", "p0", "tol_residual", "tol_force", "tol_delta", "config"]
res = {}
for name in ("flags", "config"):
    j = json.load(open("%s/%s.json" % (work, name)))
    for k in spec:
        check(k in j, "%s.json: key %s missing" % (name, k))
    for k, v in inputs.items():
        check(j.get(k) == v, "%s.json: %s = %r, expected %r" % (name, k, j.get(k), v))
    check(j.get("converged") is True, "%s.json: not converged (%s)" % (name, j.get("reason")))
    with h5py.File("%s/%s.h5" % (work, name), "r") as f:
        n = j["grid"]
        for d, shape in (("P", (n, n)), ("H", (n, n)), ("X", (n,)), ("Y", (n,))):
            check(d in f, "%s.h5: dataset /%s missing" % (name, d))
            if d in f:
                check(f[d].shape == shape, "%s.h5: /%s shape %s, expected %s" % (name, d, f[d].shape, shape))
        if "X" in f and "Y" in f:
            check(np.all(np.diff(f["X"][()]) > 0) and np.all(np.diff(f["Y"][()]) > 0),
                  "%s.h5: X or Y not increasing" % name)
        a = {k: (v.decode() if isinstance(v, bytes) else v) for k, v in f.attrs.items()}
        for k in input_keys + ["set", "domain", "delta_inf", "hc", "hmin", "pmax", "status", "commit"]:
            check(k in a, "%s.h5: attribute %s missing" % (name, k))
        for k in input_keys + ["delta_inf", "hc", "hmin", "pmax", "cycles"]:
            if k in a and k in j:
                check(a[k] == j[k], "%s.h5: attribute %s = %r, JSON has %r" % (name, k, a[k], j[k]))
        if "domain" in a:
            check(list(a["domain"]) == [j["domain"]["x_in"], j["domain"]["x_out"], j["domain"]["y_half"]],
                  "%s.h5: attribute domain %s differs from the JSON" % (name, a["domain"]))
        res[name] = (j, a)
jf, af = res["flags"]
jc, ac = res["config"]
check(jf["config"] == "" and af.get("set") == "", "flags run: config/set attributes not empty")
check(jc["config"].endswith("case.toml") and ac.get("config") == jc["config"], "config run: config path not recorded")
check(jc["set"] == ["solver.max_cycles=40"] and ac.get("set") == "solver.max_cycles=40",
      "config run: --set override not recorded (JSON %r, HDF5 %r)" % (jc["set"], ac.get("set")))
check(jf["delta_inf"] == jc["delta_inf"],
      "delta_inf differs: flags %r, --config %r" % (jf["delta_inf"], jc["delta_inf"]))
if errors:
    print("\n".join("FAIL " + e for e in errors))
    sys.exit(1)
print("ok: %d JSON keys, P/H %dx%d, delta_inf %.6f (flags) == %.6f (--config)"
      % (len(jf), jf["grid"], jf["grid"], jf["delta_inf"], jc["delta_inf"]))
PY
echo "== scripts/ehl_plot_case.py flags.h5 (README form: the PNG path defaults to flags.png)"
"$PY" "$here/../../../scripts/ehl_plot_case.py" "$work/flags.h5"
test -s "$work/flags.png"
echo "solve outputs: ok"
