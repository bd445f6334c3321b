#!/usr/bin/python3
"""Tables of the triaxial friction-limit study (scripts/repro/triaxial_friction_limit.sh)
beside [CriticalStateDEM] Table 2 and Eqs. 12, 13, 15.

    scripts/repro/triaxial_friction_limit_table.py [--confining 10,40] [DIR]

DIR (default docs/examples/data/triaxial-friction-limit) holds the study's <name>.txt
summaries; the Markdown tables go to stdout. --confining keeps only the runs at the
listed sigma_3 (kPa), for the dry fit and the M_w fits too. Stresses in kPa, compression positive.
Per wet run: M = q/p, q_cont/p_cont, e, S_r, p_cap = p - p_cont (< 0), the one-point
M_w of Eq. 12, (q - M_s p_cont) / (p - p_cont), with the paper's M_s = 0.73 and with
the dry M of the same confining stress; Eq. 13 with Table 2's M_w and M_s = 0.73; Eq. 15
with Table 2 (Gamma_s = 1.755, lambda_s = 9.89e-5, lambda_w) and the lambda_w the run
implies against the dry e of the same confining stress. Per suction and limit: M_w by
least squares over the confining stresses (q - M_s p_cont = M_w (p - p_cont), through
the origin, the fit of theory::fit_capillary_stress_ratio), value +- standard error.
"""
import glob
import math
import os
import re
import sys

TABLE2 = {20: (9.75, 0.22, 0.0404), 50: (3.39, 0.24, 0.0337), 100: (1.19, 0.33, 0.0484),
          200: (0.411, 0.37, 0.0432), 300: (0.196, 0.38, 0.0427), 700: (0.042, 0.42, 0.0398),
          5000: (0.000876, 0.59, 0.0407)}  # suction kPa: S_r %, M_w, lambda_w
MS, GAMMA_S, LAMBDA_S, P_A = 0.73, 1.755, 9.89e-5, 101.0


def num(key, text):
    m = re.search(re.escape(key) + r"\s*=?\s*([-+0-9.eE]+)", text)
    if not m:
        raise SystemExit(f"field '{key}' missing")
    return float(m.group(1))


def parse(path):
    t = open(path).read()
    head = t.splitlines()[0]
    r = {"name": os.path.basename(path)[:-4]}
    r["n"] = int(num("n =", head))
    r["conf"] = num("sigma_3 =", head)
    r["S"] = num("suction =", head)
    m = re.search(r"friction limit (\w+)", head)
    r["limit"] = m.group(1) if r["S"] > 0 else "-"
    for k, key in [("q", "q ="), ("p", " p ="), ("p_cont", "p_cont ="), ("q_cont", "q_cont ="),
                   ("M", "M = q/p ="), ("e", " e ="), ("S_r", "S_r ="), ("e0", "e0 ="),
                   ("Z_s", "omega_s ="), ("Z_w", "omega_w ="), ("dDs", "dD^s ="), ("dG", "dG^sf ="),
                   ("dDw", "dD^w ="), ("dDsG", "dD^sG^sf ="), ("Ms20", "M_s(Eq.20) ="), ("Mw21", "M_w(Eq.21) ="), ("uf", "mean")]:
        r[k] = num(key, t.split("critical state")[1] if k not in ("e0", "uf") else t)
    r["uf_max"] = num("max", t.split("unbalanced")[1])
    r["p_cap"] = r["p"] - r["p_cont"]
    return r


def main():
    args = sys.argv[1:]
    keep = None
    if len(args) >= 2 and args[0] == "--confining":
        keep = {float(v) for v in args[1].split(",")}
        args = args[2:]
    d = args[0] if args else "docs/examples/data/triaxial-friction-limit"
    runs = [parse(p) for p in sorted(glob.glob(os.path.join(d, "*.txt")))]
    if keep is not None:
        runs = [r for r in runs if r["conf"] in keep]
    if not runs:
        raise SystemExit(f"no *.txt in {d}")
    dry = {r["conf"]: r for r in runs if r["S"] == 0}
    wet = sorted([r for r in runs if r["S"] > 0], key=lambda r: (r["S"], r["limit"], r["conf"]))
    n = sorted({r["n"] for r in runs})
    print(f"Spheres: {', '.join(map(str, n))}. Critical state = means over eps_1 in [0.27, 0.40].\n")
    print("| sigma_3 | M = q/p (dry) | e | p | omega_s | dD^s | dG^sf | dD^sG^sf | M_s Eq. 20 | UF mean / max |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for c in sorted(dry):
        r = dry[c]
        print(f"| {c:g} | {r['M']:.3f} | {r['e']:.3f} | {r['p']:.2f} | {r['Z_s']:.2f} | {r['dDs']:.3f} | "
              f"{r['dG']:.3f} | {r['dDsG']:.3f} | {r['Ms20']:.3f} | {r['uf']:.4f} / {r['uf_max']:.3f} |")
    if dry:
        Ms_fit = sum(r["q"] * r["p"] for r in dry.values()) / sum(r["p"] ** 2 for r in dry.values())
        print(f"\nDry M_s (q = M_s p through the origin, {len(dry)} confining stresses): {Ms_fit:.3f}; "
              f"[CriticalStateDEM]: {MS}\n")
    print("| S | limit | sigma_3 | M | Eq. 13 (Table 2) | q_cont/p_cont | dry M | p | p_cap | e | Eq. 15 e | "
          "lambda_w (own dry e) | S_r % (Table 2) | M_w Eq. 12, M_s = 0.73 | M_w, dry M | 2/5 dD^w | dD^s | dG^sf | dD^sG^sf | M_s Eq. 20 | omega_s, omega_w | e0 (dry e0) | UF mean / max |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in wet:
        t2 = TABLE2.get(int(round(r["S"])))
        x = r["p_cap"] / r["p"]
        m13 = MS * r["p_cont"] / r["p"] + t2[1] * x if t2 else float("nan")
        e15 = GAMMA_S - 1 - LAMBDA_S * r["p_cont"] / P_A - t2[2] * x if t2 else float("nan")
        dr = dry.get(r["conf"])
        mw73 = (r["q"] - MS * r["p_cont"]) / r["p_cap"]
        mwd = (r["q"] - dr["M"] * r["p_cont"]) / r["p_cap"] if dr else float("nan")
        lw = (dr["e"] - r["e"]) / x if dr else float("nan")
        sr = f"{r['S_r']:.3g} ({t2[0]:g})" if t2 else f"{r['S_r']:.3g}"
        print(f"| {r['S']:g} | {r['limit']} | {r['conf']:g} | {r['M']:.3f} | {m13:.3f} | {r['q_cont'] / r['p_cont']:.3f} | "
              f"{dr['M'] if dr else float('nan'):.3f} | {r['p']:.2f} | {r['p_cap']:.2f} | {r['e']:.3f} | {e15:.3f} | {lw:.3f} | "
              f"{sr} | {mw73:+.3f} | {mwd:+.3f} | {r['Mw21']:.3f} | {r['dDs']:.3f} | {r['dG']:.3f} | {r['dDsG']:.3f} | {r['Ms20']:.3f} | "
              f"{r['Z_s']:.2f}, {r['Z_w']:.2f} | {r['e0']:.3f} ({dr['e0'] if dr else float('nan'):.3f}) | {r['uf']:.4f} / {r['uf_max']:.3f} |")
    print("\nM_w of Eq. 12 by least squares over the confining stresses (value +- standard error):\n")
    print("| S | limit | sigma_3 used | M_w, M_s = 0.73 | M_w, M_s = dry fit | [CriticalStateDEM] M_w (Table 2) |")
    print("|---|---|---|---|---|---|")
    groups = {}
    for r in wet:
        groups.setdefault((r["S"], r["limit"]), []).append(r)
    for (S, lim), rs in sorted(groups.items()):
        out = []
        for Ms in (MS, Ms_fit if dry else MS):
            xs = [r["p_cap"] for r in rs]
            ys = [r["q"] - Ms * r["p_cont"] for r in rs]
            sxx = sum(v * v for v in xs)
            b = sum(a * c for a, c in zip(xs, ys)) / sxx
            if len(rs) > 1:
                res = sum((c - b * a) ** 2 for a, c in zip(xs, ys)) / (len(rs) - 1)
                out.append(f"{b:+.3f} +- {math.sqrt(res / sxx):.3f}")
            else:
                out.append(f"{b:+.3f} (one point)")
        t2 = TABLE2.get(int(round(S)))
        used = ", ".join(f"{r['conf']:g}" for r in rs)
        print(f"| {S:g} | {lim} | {used} | {out[0]} | {out[1]} | "
              f"{t2[1] if t2 else '-'} |")


if __name__ == "__main__":
    main()
