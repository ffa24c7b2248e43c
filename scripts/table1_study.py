#!/usr/bin/python3
"""Table 1 of the paper (6202, 60 N axial, non-rotating) side by side with bearing_sim, and how the
result moves with the uncertain inputs (radial clearance, outer shoulder diameter, ball diameter).

usage: scripts/table1_study.py [--sim build/release/bearing_sim/bearing_sim] [--config configs/6202.toml]
Prints a Markdown table (used in docs/paper_reproduction.md).
"""
import argparse
import json
import subprocess
import sys
import tempfile

PAPER = [("tilting", 0.8), ("axial", 3.3), ("radial", 9.0), ("flexural out-of-plane", 11.8), ("flexural in-plane", 12.7)]


def modes(sim, config, sets):
    with tempfile.TemporaryDirectory() as tmp:
        cmd = [sim, "modes", config, "--json", "--out", tmp, "--set", "operating.shaft_speed=0"]
        for s in sets:
            cmd += ["--set", s]
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit(f"table1_study: {' '.join(cmd)} failed:\n{r.stderr}")
        j = json.loads(r.stdout)
    first = {}
    for m in j["modes"]:
        first.setdefault(m["label"], m["f_hz"])
    alpha = j["static"]["balls"][0]["alpha_inner_deg"]
    return first, alpha


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sim", default="build/release/bearing_sim/bearing_sim",
                    help="bearing_sim executable (default build/release/bearing_sim/bearing_sim)")
    ap.add_argument("--config", default="configs/6202.toml", help="bearing config (default configs/6202.toml)")
    a = ap.parse_args()
    variants = [
        ("defaults (P_d 10 um, shoulder 30.4 mm, D 5.953 mm)", []),
        ("P_d = 3 um", ["geometry.radial_clearance=3e-6"]),
        ("P_d = 18 um", ["geometry.radial_clearance=18e-6"]),
        ("shoulder 30.0 mm", ["geometry.outer_shoulder_diameter=30.0e-3"]),
        ("shoulder 30.6 mm", ["geometry.outer_shoulder_diameter=30.6e-3"]),
        ("D 5.556 mm, d_m 25.4 mm", ["geometry.ball_diameter=5.556e-3", "geometry.pitch_diameter=25.4e-3"]),
        ("rigid outer ring", ["ring.model=rigid"]),
    ]
    rows = []
    for name, sets in variants:
        f, alpha = modes(a.sim, a.config, sets)
        rows.append((name, alpha, [f.get(l) for l, _ in PAPER]))
    head = "| case | contact angle [deg] | " + " | ".join(f"{l} [kHz]" for l, _ in PAPER) + " |"
    print(head)
    print("|" + "---|" * (2 + len(PAPER)))
    print("| paper, Table 1 | - | " + " | ".join(f"{v:.1f}" for _, v in PAPER) + " |")
    for name, alpha, fs in rows:
        cells = [f"{x / 1e3:.2f}" if x else "-" for x in fs]
        print(f"| {name} | {alpha:.2f} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
