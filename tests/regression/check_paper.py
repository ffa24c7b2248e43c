#!/usr/bin/python3
"""Regression check of the quick paper reproduction: every golden value of paper_golden.json must be
present in DIR/key_numbers.json and within its tolerance (|ours - golden| <= abs + rel * |golden|).

usage: check_paper.py DIR/key_numbers.json paper_golden.json

The golden values are updated deliberately (edit paper_golden.json with the reason in the commit message),
never automatically. Prints every comparison; exits 1 listing the failures.
"""
import json
import math
import sys


def main():
    if len(sys.argv) == 2 and sys.argv[1] in ("-h", "--help"):
        print(__doc__)
        sys.exit(0)
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    ours = json.load(open(sys.argv[1]))
    golden = json.load(open(sys.argv[2]))["values"]
    bad = []
    for name, g in sorted(golden.items()):
        v = ours.get(name)
        tol = g.get("abs", 0.0) + g.get("rel", 0.0) * abs(g["value"])
        if v is None or not math.isfinite(v):
            bad.append(f"{name}: missing or not finite in {sys.argv[1]}")
            print(f"FAIL {name}: missing")
            continue
        ok = abs(v - g["value"]) <= tol
        print(f"{'ok  ' if ok else 'FAIL'} {name}: ours {v:.6g}, golden {g['value']:.6g} +- {tol:.3g}")
        if not ok:
            bad.append(f"{name}: {v:.6g} vs golden {g['value']:.6g} +- {tol:.3g}")
    if bad:
        print(f"check_paper: {len(bad)} of {len(golden)} key numbers out of tolerance:\n  " + "\n  ".join(bad))
        sys.exit(1)
    print(f"check_paper: all {len(golden)} key numbers within tolerance")


if __name__ == "__main__":
    main()
