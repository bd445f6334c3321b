#!/usr/bin/python3
"""Tables of the [AgglomerateImpact] size and size-distribution study
(scripts/repro/impact_study.sh) beside the paper's Eqs. 15-17.

    scripts/repro/impact_study_table.py [--csv FILE] [DIR]

DIR (default docs/examples/data/impact-study) holds the study's <name>.csv (the
program's summary.csv, one row per bond type) and <name>.cmd (wall and CPU seconds);
the Markdown tables go to stdout. Names: n<N> (diameters uniform by number) or v<N>
(uniform by volume), -s<seed> for seeds other than 1, -ic for a run whose v0 gives the
I_c of the 2,000-sphere runs (compared with them at the end, kept out of the other tables);
-rev or -irr for a run of one bond type (its run time is that bond type's alone); -v<v0>
for a run at another v0 (m/s), kept out of the size tables: at the paper's N, a table of
the I_c per bond type, the slopes between them and the rev - irr gaps.

Per run and bond type: <d> (number mean), D_0, I_c (Eq. 14, the run's own v_i, D_0,
<d>), sigma_p/sigma_c beside Eq. 15, D_stop/D_0 (deposit height; centroid height in
brackets) beside Eq. 16, Delta E/E and (Delta E/E)/(v_i/v_p) beside Eq. 17, all at the
run's own I_c with the paper's coefficients (the program's master_* columns), Z, Z_lost.
Then, for the runs by number of seed 1: the change of each ratio to the paper from one
N to the next; the scatter over seeds at one N; the change from number to volume at the
same N and seed; and a fit q(N) = q_inf + A N^(-1/3) (surface-to-volume scaling of a
sphere of N grains) over the sizes below the paper's 31,470 spheres, evaluated there
(beside the run at 31,470, when there is one) and at N -> infinity.
--csv FILE also writes the per-run values (one row per run and bond type) for
docs/plots/impact_study.gp.
"""
import csv
import glob
import math
import os
import re
import sys

N_PAPER = 31470


def load(d):
    runs = []
    for path in sorted(glob.glob(os.path.join(d, "*.csv"))):
        name = os.path.basename(path)[:-4]
        m = re.fullmatch(r"([nv])(\d+)(?:-s(\d+))?(-ic)?(?:-(rev|irr))?(?:-v(\d+))?", name)
        if not m:
            continue
        cmd = open(path[:-4] + ".cmd").read()
        wall = float(re.search(r"wall_s: ([0-9.]+)", cmd).group(1))
        cpu = float(re.search(r"cpu_s: ([0-9.]+)", cmd).group(1))
        for row in csv.DictReader(open(path)):
            r = {k: (v if k == "bonds" else float(v)) for k, v in row.items()}
            r.update(name=name, dist="number" if m.group(1) == "n" else "volume", N=int(m.group(2)),
                     seed=int(m.group(3) or 1), ic=m.group(4) is not None, wall=wall, cpu=cpu,
                     one_bond=m.group(5) is not None, other_v=m.group(6) is not None)
            r["s_rel"] = r["sigma_p_over_sigma_c"] / r["master_sigma"]
            r["D_diff"] = r["D_stop_over_D0"] - r["master_D"]
            r["E_rel"] = r["dE_norm"] / r["master_E"]
            runs.append(r)
    return runs


def line_fit(xs, ys):
    """Least-squares line y = a + b x: (a, b)."""
    n = len(xs)
    mx, my = sum(xs) / n, sum(ys) / n
    b = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
    return my - b * mx, b


def quad_fit(xs, ys):
    """Least-squares y = a x^2 + b x + c (normal equations, 3 x 3): (a, b, c)."""
    S = [[sum(x ** (i + j) for x in xs) for j in range(3)] for i in range(3)]
    t = [sum(y * x ** i for x, y in zip(xs, ys)) for i in range(3)]
    # Gaussian elimination on [S | t], unknowns (c, b, a)
    m = [row[:] + [v] for row, v in zip(S, t)]
    for k in range(3):
        piv = max(range(k, 3), key=lambda i: abs(m[i][k]))
        m[k], m[piv] = m[piv], m[k]
        for i in range(k + 1, 3):
            f = m[i][k] / m[k][k]
            m[i] = [u - f * w for u, w in zip(m[i], m[k])]
    sol = [0.0] * 3
    for i in (2, 1, 0):
        sol[i] = (m[i][3] - sum(m[i][j] * sol[j] for j in range(i + 1, 3))) / m[i][i]
    c, b, a = sol
    return a, b, c


def fmt(x, p=3):
    return f"{x:.{p}f}"


def mean_sd(xs):
    m = sum(xs) / len(xs)
    sd = math.sqrt(sum((x - m) ** 2 for x in xs) / (len(xs) - 1)) if len(xs) > 1 else float("nan")
    return m, sd


def fit_inv_cbrt(points):
    """Least squares q = q_inf + A N^(-1/3) over (N, q); returns q_inf, A."""
    return line_fit([n ** (-1 / 3) for n, _ in points], [q for _, q in points])


QUANT = [("s_rel", "(sigma_p/sigma_c) / Eq. 15"), ("D_diff", "D_stop/D_0 - Eq. 16"),
         ("E_rel", "(Delta E/E)/(v_i/v_p) / Eq. 17"), ("Z", "Z"), ("Z_lost", "Z_lost")]


CSV_COLS = ["name", "bonds", "dist", "N", "seed", "v0", "ic", "mean_d", "D0", "phi", "I_c", "t_peak", "sigma_run_max_over_sigma_c", "sigma_p_over_sigma_c", "master_sigma",
            "s_rel", "D_stop_over_D0", "D_stop_centroid_over_D0", "master_D", "D_diff", "dE_over_E", "dE_norm",
            "master_E", "E_rel", "Z", "Z_lost", "at_rest", "wall", "cpu"]


def main():
    args = sys.argv[1:]
    csv_out = None
    if len(args) >= 2 and args[0] == "--csv":
        csv_out = args[1]
        args = args[2:]
    d = args[0] if args else "docs/examples/data/impact-study"
    runs = load(d)
    if not runs:
        raise SystemExit(f"impact_study_table.py: no study results in {d}")
    runs.sort(key=lambda r: (r["bonds"] != "reversible", r["dist"], r["N"], r["seed"]))
    if csv_out:
        with open(csv_out, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(CSV_COLS)
            for r in runs:
                w.writerow([r[c] if isinstance(r[c], str) else f"{r[c]:.6g}" for c in CSV_COLS])
    print("### Runs\n")
    print("| bonds | sizes | N | seed | v0 m/s | <d> um | D_0 mm | phi | I_c | sigma_p/sigma_c (peak stage ms) | largest 0.2 ms mean | Eq. 15 | ratio "
          "| D_stop/D_0 (centroid) | Eq. 16 | Delta E/E | (Delta E/E)/(v_i/v_p) | Eq. 17 | ratio "
          "| Z | Z_lost | at rest | wall s | CPU s |")
    print("|" + "---|" * 24)
    for r in runs:
        print(f"| {r['bonds']} | {r['dist']} | {r['N']} | {r['seed']} | {r['v0']:g} | {r['mean_d'] * 1e6:.0f} | "
              f"{r['D0'] * 1e3:.2f} | {r['phi']:.3f} | {r['I_c']:.4f} | {fmt(r['sigma_p_over_sigma_c'])} ({r['t_peak'] * 1e3:.2f}) | "
              f"{fmt(r['sigma_run_max_over_sigma_c'])} | {fmt(r['master_sigma'])} | "
              f"{fmt(r['s_rel'])} | {fmt(r['D_stop_over_D0'])} ({fmt(r['D_stop_centroid_over_D0'])}) | "
              f"{fmt(r['master_D'])} | {fmt(r['dE_over_E'])} | {r['dE_norm']:.4f} | {r['master_E']:.4f} | "
              f"{r['E_rel']:.2f} | {r['Z']:.2f} | {r['Z_lost']:.2f} | {'yes' if r['at_rest'] else 'no'} | "
              f"{r['wall']:.0f}{' *' if r['one_bond'] else ''} | {r['cpu']:.0f}{' *' if r['one_bond'] else ''} |")
    print("\nphi: solid fraction in the sphere of the bounding diameter D_0 (sets V_agg of Eq. 11). "
          "wall and CPU seconds: the whole program (packing and both bond types; * packing and this "
          "bond type only), one core, nice 5-10, shared machine.")
    for bonds in ("reversible", "irreversible"):
        rb = [r for r in runs if r["bonds"] == bonds and not r["ic"] and not r["other_v"]]
        series = sorted((r for r in rb if r["dist"] == "number" and r["seed"] == 1), key=lambda r: r["N"])
        print(f"\n### {bonds}: size series (by number, seed 1)\n")
        below = [r for r in series if r["N"] < N_PAPER]
        fit = len(below) >= 3
        print("| quantity | " + " | ".join(f"N = {r['N']}" for r in series) + " | changes from one N to the next |"
              + (f" fit over N < {N_PAPER}, at {N_PAPER} | fit N -> inf |" if fit else ""))
        print("|---|" + "---|" * (len(series) + 1) + ("---|---|" if fit else ""))
        for key, label in QUANT:
            vals = [r[key] for r in series]
            ch = ", ".join(f"{b - a:+.3f}" for a, b in zip(vals, vals[1:]))
            line = f"| {label} | " + " | ".join(fmt(v) for v in vals) + f" | {ch} |"
            if fit:
                qi, A = fit_inv_cbrt([(r["N"], r[key]) for r in below])
                line += f" {fmt(qi + A * N_PAPER ** (-1 / 3))} | {fmt(qi)} |"
            print(line)
        print(f"\n### {bonds}: scatter over seeds (same N and sizes)\n")
        print("| sizes | N | seeds | " + " | ".join(label + " (mean +- sd)" for _, label in QUANT) + " |")
        print("|---|---|---|" + "---|" * len(QUANT))
        groups = {}
        for r in rb:
            groups.setdefault((r["dist"], r["N"]), []).append(r)
        for (dist, N), g in sorted(groups.items()):
            if len(g) < 2:
                continue
            cells = []
            for key, _ in QUANT:
                m, sd = mean_sd([r[key] for r in g])
                cells.append(f"{fmt(m)} +- {fmt(sd)}")
            print(f"| {dist} | {N} | {len(g)} | " + " | ".join(cells) + " |")
        print(f"\n### {bonds}: by volume minus by number (same N and seed)\n")
        print("| N | seed | <d> um (number -> volume) | I_c | " + " | ".join(label for _, label in QUANT) + " |")
        print("|---|---|---|---|" + "---|" * len(QUANT))
        byk = {(r["dist"], r["N"], r["seed"]): r for r in rb}
        for (dist, N, seed), v in sorted(byk.items()):
            n = byk.get(("number", N, seed))
            if dist != "volume" or n is None:
                continue
            print(f"| {N} | {seed} | {n['mean_d'] * 1e6:.0f} -> {v['mean_d'] * 1e6:.0f} | "
                  f"{n['I_c']:.4f} -> {v['I_c']:.4f} | "
                  + " | ".join(f"{v[key] - n[key]:+.3f}" for key, _ in QUANT) + " |")
    paper = [r for r in runs if r["N"] == N_PAPER and r["dist"] == "number" and r["seed"] == 1 and not r["ic"]]
    if len({r["v0"] for r in paper}) > 1:
        print(f"\n### At the paper's {N_PAPER} spheres: several I_c (v0) per bond type\n")
        print("Slopes between the lowest and the highest I_c of a bond type: measured and Eq. 15-16's "
              "over the same two I_c; rev - irr: the gap between the bond types at one I_c "
              "(relative to the irreversible value for sigma_p/sigma_c).\n")
        print("| bonds | v0 m/s | I_c | sigma_p/sigma_c | Eq. 15 | ratio | D_stop/D_0 (centroid) | Eq. 16 | "
              "(Delta E/E)/(v_i/v_p) | Eq. 17 | Z | Z_lost | at rest | CPU s |")
        print("|" + "---|" * 14)
        for bonds in ("reversible", "irreversible"):
            g = sorted((r for r in paper if r["bonds"] == bonds), key=lambda r: r["I_c"])
            for r in g:
                print(f"| {bonds} | {r['v0']:g} | {r['I_c']:.4f} | {fmt(r['sigma_p_over_sigma_c'])} | "
                      f"{fmt(r['master_sigma'])} | {fmt(r['s_rel'])} | {fmt(r['D_stop_over_D0'])} "
                      f"({fmt(r['D_stop_centroid_over_D0'])}) | {fmt(r['master_D'])} | {r['dE_norm']:.4f} | "
                      f"{r['master_E']:.4f} | {r['Z']:.2f} | {r['Z_lost']:.2f} | {'yes' if r['at_rest'] else 'no'} | "
                      f"{r['cpu']:.0f} |")
            if len(g) >= 2:
                a, b = g[0], g[-1]
                dI = b["I_c"] - a["I_c"]
                print(f"| {bonds} | slope | | d(sigma_p/sigma_c)/dI_c "
                      f"{(b['sigma_p_over_sigma_c'] - a['sigma_p_over_sigma_c']) / dI:.2f} | "
                      f"{(b['master_sigma'] - a['master_sigma']) / dI:.2f} | | "
                      f"d(D_stop/D_0)/dI_c {(b['D_stop_over_D0'] - a['D_stop_over_D0']) / dI:.2f} | "
                      f"{(b['master_D'] - a['master_D']) / dI:.2f} | | | | | | |")
        fits = []
        for bonds in ("reversible", "irreversible"):
            g = sorted((r for r in paper if r["bonds"] == bonds), key=lambda r: r["I_c"])
            if len(g) >= 3:
                fits.append((bonds, g))
        for v0 in sorted({r["v0"] for r in paper}):
            pr = {r["bonds"]: r for r in paper if r["v0"] == v0}
            if len(pr) == 2:
                rv, ir = pr["reversible"], pr["irreversible"]
                print(f"| rev - irr | {v0:g} | {rv['I_c']:.4f} | "
                      f"{(rv['sigma_p_over_sigma_c'] - ir['sigma_p_over_sigma_c']) / ir['sigma_p_over_sigma_c']:+.3f} | "
                      f"{(rv['master_sigma'] - ir['master_sigma']) / ir['master_sigma']:+.3f} | | "
                      f"{rv['D_stop_over_D0'] - ir['D_stop_over_D0']:+.3f} | {rv['master_D'] - ir['master_D']:+.3f} | "
                      f"{rv['dE_norm'] - ir['dE_norm']:+.4f} | {rv['master_E'] - ir['master_E']:+.4f} | | | | |")
        if fits:
            print("\nThe master curves' forms fitted to the runs at this size (three or more I_c; Eq. 15 "
                  "by least squares in sigma_p/sigma_c, exact through three points; Eqs. 16-17 as lines in "
                  "log-log: ln(D_0/D_stop - 1) = ln alpha + beta ln I_c, ln q = ln chi + zeta ln I_c), beside "
                  "the paper's coefficients:\n")
            print("| bonds | I_c range | Eq. 15 a, b, c | paper | Eq. 16 alpha, beta | paper | Eq. 17 chi, zeta | paper |")
            print("|---|---|---|---|---|---|---|---|")
            paper_c = {"reversible": ((125, 7.5, 0.21), (33.20, 1.61), (1.2e-3, -0.75)),
                       "irreversible": ((95, 8.1, 0.17), (60.20, 1.61), (0.8e-3, -0.75))}
            for bonds, g in fits:
                a, b, c = quad_fit([r["I_c"] for r in g], [r["sigma_p_over_sigma_c"] for r in g])
                la, beta = line_fit([math.log(r["I_c"]) for r in g], [math.log(1 / r["D_stop_over_D0"] - 1) for r in g])
                lc, zeta = line_fit([math.log(r["I_c"]) for r in g], [math.log(r["dE_norm"]) for r in g])
                pc = paper_c[bonds]
                print(f"| {bonds} | {g[0]['I_c']:.4f}-{g[-1]['I_c']:.4f} | {a:.0f}, {b:.1f}, {c:.2f} | "
                      f"{pc[0][0]}, {pc[0][1]}, {pc[0][2]} | {math.exp(la):.1f}, {beta:.2f} | {pc[1][0]}, {pc[1][1]} | "
                      f"{math.exp(lc):.2e}, {zeta:.2f} | {pc[2][0]:.1e}, {pc[2][1]} |")
    ic = [r for r in runs if r["ic"]]
    if ic:
        print("\n### Same I_c, more spheres (-ic runs against the 2,000-sphere runs of the same sizes)\n")
        print("| bonds | run | N | I_c | sigma_p/sigma_c | Eq. 15 | D_stop/D_0 (centroid) | Eq. 16 | Delta E/E "
              "| (Delta E/E)/(v_i/v_p) | Eq. 17 | Z | Z_lost |")
        print("|" + "---|" * 13)
        for r in ic:
            ref = [x for x in runs if x["bonds"] == r["bonds"] and x["dist"] == r["dist"] and x["N"] == 2000
                   and not x["ic"]]
            rows = [(f"N = 2000, {len(ref)} seeds (mean +- sd)", ref), (r["name"], [r])]
            for label, g in rows:
                def c(key, p=3):
                    m, sd = mean_sd([x[key] for x in g])
                    return f"{m:.{p}f}" + (f" +- {sd:.{p}f}" if len(g) > 1 else "")
                print(f"| {r['bonds']} | {label} | {g[0]['N']} | {c('I_c', 4)} | {c('sigma_p_over_sigma_c')} | "
                      f"{c('master_sigma')} | {c('D_stop_over_D0')} ({c('D_stop_centroid_over_D0')}) | {c('master_D')} | "
                      f"{c('dE_over_E')} | {c('dE_norm', 4)} | {c('master_E', 4)} | {c('Z', 2)} | {c('Z_lost', 2)} |")


if __name__ == "__main__":
    main()
