#!/usr/bin/python3
"""Tables of the triaxial critical-state study (scripts/repro/triaxial_study.sh
critical-state) beside [CriticalStateDEM] Table 2 and Eqs. 5, 6, 8, 12-15.

    scripts/repro/triaxial_critical_state_table.py [--csv FILE] [--stiffness DIR2]
        [--stiff-at 10:1,50:2.5,200:10] [--loose-too] [DIR]

DIR (default docs/examples/data/triaxial-critical-state) holds the study's <name>.txt
summaries, named s<sigma_3>-<d|l>-<dry|S<suction>> (d: dense, mu_prep 0; l: loose,
mu_prep 0.5). Markdown to stdout; stresses in kPa, compression positive, forces in uN.

1. Dense against loose: the start and the critical state of each pair at the same sigma_3,
   suction and E, from DIR and DIR2 (the paper: one critical state for both, Figs. 5,
   13-15).
2. The paper's figures are means of the dense and the loose sample; so are these (a
   configuration with only one of the two is marked and used as it is): M = q/p,
   q_cont/p_cont, p_cap = p - p_cont, e, S_r, q/p' with Bishop's p' = p + S_r S
   (Eqs. 7-8), the bond number Bo = f_cap_max / (p d^2), the mean contact and
   capillary forces f_cont0, f_cap0, the anisotropies, and dD^s dG^sf / 3: the joint
   anisotropy D_1 G_1 - D_3 G_3 of traceless tensors that are coaxial and axisymmetric
   about axis 1 (D_2 = D_3 = -D_1 / 2, so D_1 = 2 dD / 3), which is positive whenever
   dD^s and dG^sf are.
3. Fits: dry M_s (Eq. 5, through the origin) and Gamma_s, lambda_s (Eq. 6, xi = 1, by
   least squares); per suction M_w of Eq. 12 (q - M_s p_cont = M_w (p - p_cont), least
   squares through the origin; with the dry fit's M_s and with 0.73; and one point per
   sigma_3 with the dry M of that sigma_3), beside 2/5 dD^w (Eq. 21) and Table 2's M_w less
   the paper's 0.21 correction for M_s = 0.73 (Sec. 4.2); alpha_w of Eq. 14
   (M - M_s = alpha_w Bo, through the origin), lambda_w of Eq. 15 with the dry fit's
   Gamma_s and lambda_s, the mean S_r; each with its standard error, beside Table 2.
0. (first) The stiffness study (DIR2, default docs/examples/data/triaxial-stiffness):
   the dense packing's critical state at each E. --stiff-at sigma_3[:E],...: at these
   sigma_3 (kPa) tables 2 and 3 use the runs of DIR2 at E GPa (default 1) instead of DIR's,
   the dense packing's alone; with --loose-too, the means of dense and loose where the
   loose packing ran at every suction the dense one did. A sigma_3 that DIR lacks is
   added from DIR2 this way.
--csv FILE: the means of 2. as CSV (suction_kPa 0 = dry), the data of
docs/plots/triaxial_critical_state.gp.
"""
import glob
import math
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from triaxial_friction_limit_table import TABLE2, MS, P_A, num, parse  # noqa: E402

D_MEAN = 20e-6  # m, the scene's mean diameter (18-22 um)


def parse_all(path):
    r = parse(path)
    t = open(path).read()
    r["f_cont0"] = num("f_cont0 =", t)
    r["f_cap0"] = num("f_cap0 =", t)
    r["f_cap_max"] = num("f_cap_max =", t)
    r["Bo"] = num("(p d_mean^2) =", t)
    r["mu_prep"] = num("mu_prep", t.splitlines()[0])
    r["S_r0"] = num("S_r0 =", t)
    r["dt"] = num("dt =", t.splitlines()[0])
    m = re.match(r"s(\d+)-([dl])-", r["name"])
    ms = re.match(r"E([0-9.]+)-s(\d+)-(?:([dl])-)?", r["name"])
    if not m and not ms:
        raise SystemExit(f"{path}: name not of the form s<sigma_3>-<d|l>-... or E<GPa>-s<sigma_3>-[l-]...")
    # the stiffness study shears the dense packing unless the name says l (loose)
    r["prep"] = m.group(2) if m else (ms.group(3) or "d")
    cmd = path[:-4] + ".cmd"
    e = re.search(r"--E ([-+0-9.eE]+)", open(cmd).read()) if os.path.exists(cmd) else None
    r["E"] = float(e.group(1)) if e else 1e8
    return r


def fit_origin(xs, ys):
    """Least squares y = b x through the origin: b and its standard error (None for one point)."""
    sxx = sum(x * x for x in xs)
    b = sum(x * y for x, y in zip(xs, ys)) / sxx
    if len(xs) < 2:
        return b, None
    res = sum((y - b * x) ** 2 for x, y in zip(xs, ys)) / (len(xs) - 1)
    return b, math.sqrt(res / sxx)


def fit_line(xs, ys):
    """Least squares y = a + b x: a, b, standard errors (None below three points)."""
    n = len(xs)
    mx, my = sum(xs) / n, sum(ys) / n
    sxx = sum((x - mx) ** 2 for x in xs)
    b = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx
    a = my - b * mx
    if n < 3:
        return a, b, None, None
    s2 = sum((y - a - b * x) ** 2 for x, y in zip(xs, ys)) / (n - 2)
    return a, b, math.sqrt(s2 * (1 / n + mx * mx / sxx)), math.sqrt(s2 / sxx)


def pm(v, e, f="+.3f"):
    return f"{v:{f}}" + (f" +- {e:.3f}" if e is not None else " (no error estimate)")


def mean_of(pair, key):
    vals = [r[key] for r in pair]
    return sum(vals) / len(vals)


def stiffness_table(soft_runs, stiff_runs):
    """The same dense packing's critical state at each E (GPa), per sigma_3 and suction."""
    rows = {}
    for r in soft_runs + stiff_runs:
        if r["prep"] == "d":
            rows.setdefault((r["conf"], r["S"]), {})[r["E"]] = r
    rows = {k: v for k, v in rows.items() if len(v) > 1}
    if not rows:
        return
    print("### Stiffness (dense packing; E in GPa)\n")
    print("| sigma_3 | S | E | e0 | e | M | q_cont/p_cont | S_r % | omega_s | dD^s | dG^sf | 2/5 dD^w | dt (s) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for (c, S), v in sorted(rows.items()):
        for E, r in sorted(v.items()):
            print(f"| {c:g} | {S:g} | {E / 1e9:g} | {r['e0']:.3f} | {r['e']:.3f} | {r['M']:.3f} | "
                  f"{r['q_cont'] / r['p_cont']:.3f} | {r['S_r']:.3g} | {r['Z_s']:.2f} | {r['dDs']:.3f} | "
                  f"{r['dG']:.3f} | {r['Mw21']:.3f} | {r['dt']:.3g} |")
    print()


def main():
    args = sys.argv[1:]
    csv = None
    stiff_dir = "docs/examples/data/triaxial-stiffness"
    stiff_at = {}  # sigma_3 kPa -> E Pa
    loose_too = False
    while args and args[0] == "--loose-too" or len(args) >= 2 and args[0] in ("--csv", "--stiffness", "--stiff-at"):
        if args[0] == "--loose-too":
            loose_too = True
            args = args[1:]
            continue
        if args[0] == "--csv":
            csv = args[1]
        elif args[0] == "--stiffness":
            stiff_dir = args[1]
        else:
            for v in args[1].split(","):
                c, _, e = v.partition(":")
                stiff_at[float(c)] = float(e or 1) * 1e9
        args = args[2:]
    d = args[0] if args else "docs/examples/data/triaxial-critical-state"
    runs = [parse_all(p) for p in sorted(glob.glob(os.path.join(d, "*.txt")))]
    if not runs:
        raise SystemExit(f"no *.txt in {d}")
    stiff = [parse_all(p) for p in sorted(glob.glob(os.path.join(stiff_dir, "*.txt")))]
    print(f"Written by `scripts/repro/triaxial_critical_state_table.py {' '.join(sys.argv[1:])}` from the "
          f"`.txt` summaries in {d} and {stiff_dir} (commands, commits and run times in their `.cmd` files).\n")
    stiffness_table(runs, stiff)
    pairs = {}
    for r in runs + stiff:
        pairs.setdefault((r["conf"], r["S"], r["E"]), {})[r["prep"]] = r
    if stiff_at:
        # at these sigma_3 the analysis takes the stiffness study's runs at the E given
        # in place of DIR's (the means: see below)
        runs = [r for r in runs if r["conf"] not in stiff_at] + \
               [r for r in stiff if r["E"] == stiff_at.get(r["conf"])]
        print("In the tables after the dense-and-loose one: " + ", ".join(
            f"sigma_3 = {c:g} kPa at E = {E / 1e9:g} GPa" for c, E in sorted(stiff_at.items())) +
              f" from {stiff_dir}; the other pressures from {d}.\n")
    by = {}
    for r in runs:
        by.setdefault((r["conf"], r["S"]), {})[r["prep"]] = r
    ns = sorted({r["n"] for r in runs})
    mus = {p: sorted({r["mu_prep"] for r in runs if r["prep"] == p}) for p in "dl"}
    print(f"Spheres: {', '.join(map(str, ns))}; dense: mu_prep {mus['d']}, loose: mu_prep {mus['l']}; "
          f"{len(runs)} runs. Critical state = means over eps_1 in [0.27, 0.40].\n")

    print("### Dense and loose\n")
    print("| sigma_3 | S | E GPa | e0 dense / loose | S_r0 % dense / loose | e dense / loose | M dense / loose | S_r % dense / loose | "
          "omega_s dense / loose | omega_w dense / loose | dD^s dense / loose |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    de, dM, e0 = [], [], []
    groups = {}  # (sigma_3, E) -> [(|de|, M dense - M loose, |dS_r| relative)]
    for (c, S, E), pr in sorted(pairs.items()):
        if len(pr) < 2:
            continue
        a, b = pr["d"], pr["l"]
        de.append(abs(a["e"] - b["e"]))
        dM.append(abs(a["M"] - b["M"]))
        e0.append(abs(a["e0"] - b["e0"]))
        groups.setdefault((c, E), []).append(
            (abs(a["e"] - b["e"]), a["M"] - b["M"], abs(a["S_r"] - b["S_r"]) / a["S_r"] if S > 0 else 0.0))
        print(f"| {c:g} | {S:g} | {E / 1e9:g} | {a['e0']:.3f} / {b['e0']:.3f} | {a['S_r0']:.3g} / {b['S_r0']:.3g} | "
              f"{a['e']:.3f} / {b['e']:.3f} | "
              f"{a['M']:.3f} / {b['M']:.3f} | {a['S_r']:.3g} / {b['S_r']:.3g} | {a['Z_s']:.2f} / {b['Z_s']:.2f} | "
              f"{a['Z_w']:.2f} / {b['Z_w']:.2f} | {a['dDs']:.3f} / {b['dDs']:.3f} |")
    if de:
        print(f"\n{len(de)} pairs: |e0 dense - e0 loose| mean {sum(e0) / len(e0):.3f}; at the critical state "
              f"|e dense - e loose| mean {sum(de) / len(de):.4f}, largest {max(de):.4f}; |M dense - M loose| "
              f"mean {sum(dM) / len(dM):.4f}, largest {max(dM):.4f}.\n")
        for (c, E), g in sorted(groups.items()):
            dm = [x[1] for x in g]
            print(f"* sigma_3 = {c:g} kPa, E = {E / 1e9:g} GPa, {len(g)} pairs: |e dense - e loose| largest "
                  f"{max(x[0] for x in g):.4f}; M dense - M loose {min(dm):+.3f} to {max(dm):+.3f} (mean "
                  f"{sum(dm) / len(dm):+.3f}); S_r within {100 * max(x[2] for x in g):.1f} % (relative)")
        print()

    # means of dense and loose; at a --stiff-at pressure the dense runs alone, unless
    # --loose-too and the loose packing ran at every suction the dense one did (so that
    # wet and dry there come from the same packings; the loose ones are in the table above)
    dense_only = set()
    for c in stiff_at:
        if not loose_too:
            dense_only.add(c)
            continue
        Sd = {S for (cc, S), pr in by.items() if cc == c and "d" in pr}
        Sl = {S for (cc, S), pr in by.items() if cc == c and "l" in pr}
        if Sd != Sl:
            dense_only.add(c)
    avg = {}
    for key, pr in by.items():
        pair = [pr["d"]] if key[0] in dense_only and "d" in pr else list(pr.values())
        m = {k: mean_of(pair, k) for k in ("q", "p", "p_cont", "q_cont", "e", "S_r", "Z_s", "Z_w", "dDs", "dG",
                                           "dDsG", "dDw", "Ms20", "Mw21", "f_cont0", "f_cap0", "f_cap_max", "Bo")}
        m["M"] = m["q"] / m["p"]
        m["p_cap"] = m["p"] - m["p_cont"]
        m["both"] = len(pair) == 2
        avg[key] = m
    dry = {c: m for (c, S), m in avg.items() if S == 0}
    if csv:
        with open(csv, "w") as f:
            f.write("suction_kPa,confining_kPa,both,p,q,p_cont,q_cont,p_cap,M,e,S_r_percent,Bo,f_cont0_N,f_cap0_N,"
                    "p_bishop\n")
            for (c, S), m in sorted(avg.items(), key=lambda kv: (kv[0][1], kv[0][0])):
                f.write(f"{S:g},{c:g},{int(m['both'])},{m['p']:.6g},{m['q']:.6g},{m['p_cont']:.6g},{m['q_cont']:.6g},"
                        f"{m['p_cap']:.6g},{m['M']:.6g},{m['e']:.6g},{m['S_r']:.6g},{m['Bo']:.6g},"
                        f"{m['f_cont0']:.6g},{m['f_cap0']:.6g},{m['p'] + m['S_r'] / 100 * S:.6g}\n")
    wet = {k: m for k, m in avg.items() if k[1] > 0}

    print("### Dry (means of dense and loose)\n")
    print("| sigma_3 | M | e | p | omega_s | dD^s | dG^sf | dD^sG^sf | dD^s dG^sf / 3 | f_cont0 | M_s Eq. 20 |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for c in sorted(dry):
        m = dry[c]
        mark = "" if m["both"] else " *"
        print(f"| {c:g}{mark} | {m['M']:.3f} | {m['e']:.3f} | {m['p']:.2f} | {m['Z_s']:.2f} | {m['dDs']:.3f} | "
              f"{m['dG']:.3f} | {m['dDsG']:+.3f} | {m['dDs'] * m['dG'] / 3:+.3f} | {1e6 * m['f_cont0']:.3f} | "
              f"{m['Ms20']:.3f} |")
    Ms_fit = Ms_se = G_s = l_s = None
    if dry:
        Ms_fit, Ms_se = fit_origin([m["p"] for m in dry.values()], [m["q"] for m in dry.values()])
        print(f"\nDry M_s (Eq. 5, q = M_s p through the origin, {len(dry)} confining stresses): "
              f"{pm(Ms_fit, Ms_se, '.3f')}; [CriticalStateDEM]: {MS}.")
        if len(dry) >= 2:
            a, b, sa, sb = fit_line([m["p"] / P_A for m in dry.values()], [1 + m["e"] for m in dry.values()])
            G_s, l_s = a, -b
            print(f"Dry Eq. 6 (1 + e = Gamma_s - lambda_s p / p_a, xi = 1): Gamma_s = {pm(a, sa, '.4f')}, "
                  f"lambda_s = {pm(-b, sb, '.4f')}; [CriticalStateDEM]: 1.755, 9.89e-5.")
            print("f_cont0 / (p d^2): " + ", ".join(
                f"{m['f_cont0'] / (1e3 * m['p'] * D_MEAN ** 2):.3f} ({c:g} kPa)" for c, m in sorted(dry.items())) +
                " (f_cont0 linear in p: a constant ratio).")
        print()

    print("### Wet (means of dense and loose; * only one of the two)\n")
    print("| S | sigma_3 | M | Eq. 13 (Table 2) | q_cont/p_cont | dry M | q/p' (Bishop) | p | p_cap | e | dry e | "
          "S_r % (Table 2) | Bo | f_cont0 | f_cap0 | 2/5 dD^w | dD^s | dG^sf | dD^sG^sf | dD^s dG^sf / 3 | "
          "omega_s, omega_w |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for (c, S) in sorted(wet, key=lambda k: (k[1], k[0])):
        m = wet[(c, S)]
        t2 = TABLE2.get(int(round(S)))
        x = m["p_cap"] / m["p"]
        m13 = MS * m["p_cont"] / m["p"] + t2[1] * x if t2 else float("nan")
        dr = dry.get(c)
        pb = m["p"] + m["S_r"] / 100 * S
        mark = "" if m["both"] else " *"
        print(f"| {S:g} | {c:g}{mark} | {m['M']:.3f} | {m13:.3f} | {m['q_cont'] / m['p_cont']:.3f} | "
              f"{dr['M'] if dr else float('nan'):.3f} | {m['q'] / pb:.3f} | {m['p']:.2f} | {m['p_cap']:.2f} | "
              f"{m['e']:.3f} | {dr['e'] if dr else float('nan'):.3f} | {m['S_r']:.3g} ({t2[0] if t2 else '-'}) | "
              f"{m['Bo']:.3f} | {1e6 * m['f_cont0']:.3f} | {1e6 * m['f_cap0']:+.3f} | {m['Mw21']:.3f} | "
              f"{m['dDs']:.3f} | {m['dG']:.3f} | {m['dDsG']:+.3f} | {m['dDs'] * m['dG'] / 3:+.3f} | "
              f"{m['Z_s']:.2f}, {m['Z_w']:.2f} |")

    print("\n### Per suction: fits over the confining stresses\n")
    print("| S | sigma_3 used | M_w, M_s = dry fit | M_w, M_s = 0.73 | M_w per sigma_3, M_s = its dry M | M_w Table 2 | "
          "2/5 dD^w mean | Table 2 M_w - 0.21 | alpha_w (Eq. 14) | "
          "lambda_w (Eq. 15, dry Gamma_s, lambda_s) | lambda_w Table 2 | S_r % mean | S_r % Table 2 | p_cap mean |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for S in sorted({k[1] for k in wet}):
        ms = [wet[k] for k in sorted(wet) if k[1] == S]
        cs = [k[0] for k in sorted(wet) if k[1] == S]
        t2 = TABLE2.get(int(round(S)))
        xs = [m["p_cap"] for m in ms]
        cells = []
        for M_s in (Ms_fit if Ms_fit is not None else MS, MS):
            b, se = fit_origin(xs, [m["q"] - M_s * m["p_cont"] for m in ms])
            cells.append(pm(b, se))
        M_s = Ms_fit if Ms_fit is not None else MS
        aw, aws = fit_origin([m["Bo"] for m in ms], [m["M"] - M_s for m in ms])
        if G_s is not None:
            lw, lws = fit_origin([m["p_cap"] / m["p"] for m in ms],
                                 [G_s - l_s * m["p_cont"] / P_A - 1 - m["e"] for m in ms])
            lwc = pm(lw, lws, ".3f")
        else:
            lwc = "-"
        own = ", ".join(f"{(m['q'] - dry[c]['M'] * m['p_cont']) / m['p_cap']:+.3f}" if c in dry else "-"
                        for c, m in zip(cs, ms))
        dw = sum(m["Mw21"] for m in ms) / len(ms)
        sr = sum(m["S_r"] for m in ms) / len(ms)
        pc = sum(m["p_cap"] for m in ms) / len(ms)
        print(f"| {S:g} | {', '.join(f'{c:g}' for c in cs)} | {cells[0]} | {cells[1]} | {own} | {t2[1] if t2 else '-'} | "
              f"{dw:.3f} | {f'{t2[1] - 0.21:.2f}' if t2 else '-'} | {pm(aw, aws)} | {lwc} | {t2[2] if t2 else '-'} | {sr:.3g} | {t2[0] if t2 else '-'} | {pc:.2f} |")


if __name__ == "__main__":
    main()
