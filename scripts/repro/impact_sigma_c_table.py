#!/usr/bin/python3
"""Z and Z_lost against sigma_c (four cohesive stresses per curve), and I_m against I_c,
for the 400-sphere sweep of [AgglomerateImpact] (docs/reproduction.md A30, A31, A34).

    scripts/repro/impact_sigma_c_table.py [SWEEP_CSV [DIR]]

SWEEP_CSV (default docs/examples/agglomerate_impact_sweep.csv): agglomerate_impact
--sweep (sigma_c = 8 and 32 kPa); DIR (default docs/examples/data/impact-sigma-c): the
summaries of scripts/repro/impact_sigma_c.sh (16 and 4 kPa, same packing). Markdown to
stdout. Per bond type, eta and v0: Z and Z_lost at each sigma_c, and the sign of the
second differences in sigma_c (concave: all < 0; convex: all > 0); sigma_p/sigma_c and
D_stop/D_0, and the reversible-minus-irreversible gaps. Then I_m =
sqrt(Ca (a + St)) (Eq. 13, a = 1e-3) against I_c = sqrt(Ca St) (Eq. 14) over every run.
"""
import csv
import glob
import math
import os
import sys

RHO = 2600.0  # kg/m^3, the scene's grain density (examples/agglomerate_impact/scene.hpp)


def rows(path):
    return [{k: (v if k == "bonds" else float(v)) for k, v in r.items()} for r in csv.DictReader(open(path))]


def shape(xs, ys):
    """Signs of the second differences of y in x (unequal spacing); '-' below 3 points."""
    if len(xs) < 3:
        return "-"
    lx = xs
    d2 = []
    for i in range(1, len(xs) - 1):
        s1 = (ys[i] - ys[i - 1]) / (lx[i] - lx[i - 1])
        s2 = (ys[i + 1] - ys[i]) / (lx[i + 1] - lx[i])
        d2.append((s2 - s1) * 1e3)  # per kPa
    if all(d < 0 for d in d2):
        return "concave"
    if all(d > 0 for d in d2):
        return "convex"
    return "mixed (" + ", ".join(f"{d:+.2g}" for d in d2) + " per kPa)"


def main():
    sweep = sys.argv[1] if len(sys.argv) > 1 else "docs/examples/agglomerate_impact_sweep.csv"
    d = sys.argv[2] if len(sys.argv) > 2 else "docs/examples/data/impact-sigma-c"
    runs = rows(sweep)
    for p in sorted(glob.glob(os.path.join(d, "*.csv"))):
        runs += rows(p)
    print(f"Written by `scripts/repro/impact_sigma_c_table.py` from {sweep} and {d}/*.csv "
          f"({len(runs)} runs of 400 spheres, one packing).\n")
    curves = {}
    for r in runs:
        curves.setdefault((r["bonds"], r["eta"], r["v0"]), []).append(r)
    print("| bonds | eta Pa s | v0 m/s | sigma_c kPa | Z | Z shape | Z_lost | Z_lost shape |")
    print("|---|---|---|---|---|---|---|---|")
    for (b, e, v), g in sorted(curves.items()):
        g.sort(key=lambda r: r["sigma_c"])
        xs = [r["sigma_c"] for r in g]
        print(f"| {b} | {e:g} | {v:g} | " + ", ".join(f"{x / 1e3:.1f}" for x in xs) + " | "
              + ", ".join(f"{r['Z']:.2f}" for r in g) + f" | {shape(xs, [r['Z'] for r in g])} | "
              + ", ".join(f"{r['Z_lost']:.2f}" for r in g) + f" | {shape(xs, [r['Z_lost'] for r in g])} |")
    print("\n| bonds | eta Pa s | v0 m/s | sigma_p/sigma_c | D_stop/D_0 |")
    print("|---|---|---|---|---|")
    for (b, e, v), g in sorted(curves.items()):
        print(f"| {b} | {e:g} | {v:g} | " + ", ".join(f"{r['sigma_p_over_sigma_c']:.3f}" for r in g) + " | "
              + ", ".join(f"{r['D_stop_over_D0']:.3f}" for r in g) + " |")
    print("\nReversible minus irreversible at each sigma_c (same order): sigma_p/sigma_c relative to the "
          "irreversible value, D_stop/D_0 difference.\n")
    print("| eta Pa s | v0 m/s | sigma_p/sigma_c | D_stop/D_0 |")
    print("|---|---|---|---|")
    for (b, e, v), g in sorted(curves.items()):
        if b != "reversible" or ("irreversible", e, v) not in curves:
            continue
        h = curves[("irreversible", e, v)]
        print(f"| {e:g} | {v:g} | " + ", ".join(
            f"{(x['sigma_p_over_sigma_c'] - y['sigma_p_over_sigma_c']) / y['sigma_p_over_sigma_c']:+.3f}"
            for x, y in zip(g, h)) + " | " + ", ".join(
            f"{x['D_stop_over_D0'] - y['D_stop_over_D0']:+.3f}" for x, y in zip(g, h)) + " |")
    rel = []
    for r in runs:
        gd = r["v_i"] / r["D0"]
        ca = r["eta"] * gd * r["mean_d"] / (math.pi * r["gamma"])
        st = RHO * r["mean_d"] ** 2 * gd / r["eta"]
        rel.append((math.sqrt(ca * (1e-3 + st)) / r["I_c"] - 1, ca, st))
    print(f"\nI_m (a = 1e-3) / I_c - 1 over the {len(rel)} runs: {min(x[0] for x in rel):.2e} to "
          f"{max(x[0] for x in rel):.2e} (Ca {min(x[1] for x in rel):.2g} to {max(x[1] for x in rel):.2g}, "
          f"St {min(x[2] for x in rel):.2g} to {max(x[2] for x in rel):.2g}).")


if __name__ == "__main__":
    main()
