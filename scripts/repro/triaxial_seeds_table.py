#!/usr/bin/python3
"""The scatter of the triaxial critical state between packings ([CriticalStateDEM]):
seeds 3 and 4 (scripts/repro/triaxial_study.sh seeds) beside seed 2 of the stiffness
study, the dense packing at 10 kPa and E = 1 GPa, dry and at S = 100 kPa.

    scripts/repro/triaxial_seeds_table.py [SEEDS_DIR [STIFFNESS_DIR]]

Defaults: docs/examples/data/triaxial-seeds and docs/examples/data/triaxial-stiffness.
Markdown to stdout: each run's critical state (means over eps_1 in [0.27, 0.40]), then
mean and sample standard deviation over the seeds of M, q_cont/p_cont, e, S_r, p_cap,
omega_s, dD^s, dG^sf and the one-point M_w of Eq. 12 with the dry M of the same seed.
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from triaxial_friction_limit_table import parse  # noqa: E402

KEYS = [("M", "M", 3), ("qp_cont", "q_cont/p_cont", 3), ("e", "e", 3), ("S_r", "S_r %", 3),
        ("p_cap", "p_cap kPa", 2), ("Z_s", "omega_s", 2), ("dDs", "dD^s", 3), ("dG", "dG^sf", 3)]


def mean_sd(xs):
    m = sum(xs) / len(xs)
    return m, (math.sqrt(sum((x - m) ** 2 for x in xs) / (len(xs) - 1)) if len(xs) > 1 else 0.0)


def main():
    sd_dir = sys.argv[1] if len(sys.argv) > 1 else "docs/examples/data/triaxial-seeds"
    st_dir = sys.argv[2] if len(sys.argv) > 2 else "docs/examples/data/triaxial-stiffness"
    runs = {}  # (kind, seed) -> run
    for kind in ("dry", "S100"):
        p = os.path.join(st_dir, f"E1-s10-{kind}.txt")
        if os.path.exists(p):
            runs[(kind, 2)] = parse(p)
        for seed in (3, 4):
            p = os.path.join(sd_dir, f"seed{seed}-E1-s10-{kind}.txt")
            if os.path.exists(p):
                runs[(kind, seed)] = parse(p)
    if not runs:
        raise SystemExit("triaxial_seeds_table.py: no runs found")
    for r in runs.values():
        r["qp_cont"] = r["q_cont"] / r["p_cont"]
    print(f"Written by `scripts/repro/triaxial_seeds_table.py` from {sd_dir} (seeds 3, 4) and {st_dir} "
          "(seed 2): dense packing, 10 kPa, E = 1 GPa, 4,000 spheres.\n")
    print("| run | seed | e0 | " + " | ".join(label for _, label, _ in KEYS) + " |")
    print("|---|---|---|" + "---|" * len(KEYS))
    for (kind, seed), r in sorted(runs.items()):
        print(f"| {kind} | {seed} | {r['e0']:.3f} | " + " | ".join(f"{r[k]:.{d}f}" for k, _, d in KEYS) + " |")
    print("\n| run | seeds | " + " | ".join(label + " (mean +- sd)" for _, label, _ in KEYS) + " | M_w (Eq. 12, own dry M) |")
    print("|---|---|" + "---|" * (len(KEYS) + 1))
    for kind in ("dry", "S100"):
        g = [r for (k, _), r in sorted(runs.items()) if k == kind]
        if not g:
            continue
        cells = []
        for k, _, d in KEYS:
            m, sd = mean_sd([r[k] for r in g])
            cells.append(f"{m:.{d}f} +- {sd:.{d}f}")
        mw = "-"
        if kind == "S100":
            vals = [(r["q"] - runs[("dry", s)]["M"] * r["p_cont"]) / (r["p"] - r["p_cont"])
                    for (k, s), r in sorted(runs.items()) if k == kind and ("dry", s) in runs]
            if vals:
                m, sd = mean_sd(vals)
                mw = f"{m:+.3f} +- {sd:.3f} ({', '.join(f'{v:+.3f}' for v in vals)})"
        print(f"| {kind} | {len(g)} | " + " | ".join(cells) + f" | {mw} |")


if __name__ == "__main__":
    main()
