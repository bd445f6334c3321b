#!/usr/bin/python3
"""Table of the Coulomb cohesion study ([CoulombCohesion]; scripts/repro/cohesion_study.sh).

    /usr/bin/python3 scripts/repro/cohesion_table.py [DIR] [--dat PREFIX]

DIR: the study's folder (default docs/examples/data/cohesion-study). --dat PREFIX also
writes PREFIX_ratio.dat (c/c_th against size ratio, gravity on, V_b = 5e-4) and
PREFIX_water.dat (one line per gravity-on shear run at size ratio 2) for
docs/plots/cohesion_study.gp. Reads every
finished configuration (<name>.txt with its .summary.csv, .yield.csv, .cmd) and prints,
per group of configurations that differ only by the seed (mode, size ratio, bridge
volume, gravity, capillary law, growth steps), the mean and the sample standard
deviation over the seeds of:
  c, mu          intercept and slope of the peak yield line (tau_peak against sigma_n
                 measured at the peak) and of the late-shear line (means over shear
                 strain 0.15-0.3);
  c/c_th         c over mu sigma_th (Eq. 8) with the sample's s (Eq. 7) and with s = 1,
                 and over mu sigma_th_h (kappa_h = f0/R_h with s_h = <d>^3/<d^3>, not in the
                 paper: docs/theory.md; runs made before it was reported show '-');
  z, gap, phi    bonds per sphere, gap bridges / all bonds, solid fraction of the slab
                 after consolidation (mean over the three normal stresses);
  kappa          f0 / sqrt(R1 R2) of the run's law (Soulie's fit or the exact bridge,
                 --law), mean over the bonds (Eq. 2); kappa_h = f0 / R_h likewise;
  sigma_t        tension runs: the peak tensile stress, and c/mu of the shear runs of
                 the same packings beside it (c = mu sigma_t);
  cpu            CPU seconds per run.
A last table sets the exact-law runs beside the Soulie runs of the same size ratio and seed.
Stresses in Pa, tension positive for sigma_t, compression positive for sigma_n.
"""
import csv
import math
import os
import re
import sys


def read_summary(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return {r[0]: float(r[1]) for r in rows[1:] if len(r) == 2}


def read_yield(path):
    with open(path) as f:
        return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]


NAN = float('nan')


def read_cmd(path):
    out = {}
    with open(path) as f:
        for line in f:
            k, _, v = line.partition(': ')
            out[k] = v.strip()
    return out


def option(cmd, name, default):
    m = re.search(r'--' + name + r' (\S+)', cmd)
    return m.group(1) if m else default


def mean_sd(xs):
    xs = [x for x in xs if x is not None and not math.isnan(x)]
    if not xs:
        return float('nan'), float('nan'), 0
    m = sum(xs) / len(xs)
    sd = math.sqrt(sum((x - m) ** 2 for x in xs) / (len(xs) - 1)) if len(xs) > 1 else float('nan')
    return m, sd, len(xs)


def fmt(m, sd, digits=3):
    if math.isnan(m):
        return '-'
    if math.isnan(sd):
        return f'{m:.{digits}g}'
    return f'{m:.{digits}g} +- {sd:.2g}'


def main():
    args = sys.argv[1:]
    dat = None
    if '--dat' in args:
        i = args.index('--dat')
        dat = args[i + 1]
        del args[i:i + 2]
    d = args[0] if args else 'docs/examples/data/cohesion-study'
    runs = []
    for fn in sorted(os.listdir(d)):
        if not fn.endswith('.txt') or fn.startswith('table'):
            continue
        name = fn[:-4]
        cmd = read_cmd(os.path.join(d, name + '.cmd'))
        c = cmd['command']
        r = {'name': name, 'cmd': c, 'cpu': float(cmd['cpu_s']), 'wall': float(cmd['wall_s']),
             'mode': option(c, 'mode', 'both'), 'ratio': float(option(c, 'size-ratio', '2')),
             'vratio': float(option(c, 'vratio', '1e-3')), 'g': float(option(c, 'gravity', '0')),
             'seed': int(option(c, 'seed', '1')), 'dry': '--no-dry' not in c,
             'law': option(c, 'law', 'soulie'), 'grow': int(option(c, 'grow-steps', '20000'))}
        r['sum'] = read_summary(os.path.join(d, name + '.summary.csv'))
        yp = os.path.join(d, name + '.yield.csv')
        r['yield'] = read_yield(yp) if os.path.exists(yp) else []
        runs.append(r)

    groups = {}
    for r in runs:
        groups.setdefault((r['mode'], r['ratio'], r['vratio'], r['g'], r['law'], r['grow']), []).append(r)

    print('# Coulomb cohesion study ([CoulombCohesion]): mean +- sample sd over seeds')
    print('# written by scripts/repro/cohesion_table.py from', d)
    print()
    print('## Shear route: yield lines (wet), c / c_th with s (Eq. 7), with s = 1 and with s_h (kappa_h)')
    print()
    hdr = ['size ratio', 'V_b/(<d>/2)^3', 'g m/s^2', 'law', 'growth steps', 'seeds', 's', 'c peak Pa', 'mu peak',
           'c/c_th peak (s)', 'c/c_th peak (s=1)', 'c/c_th peak (s_h)', 'c late Pa', 'mu late', 'c/c_th late (s)',
           'c/c_th late (s=1)', 'c/c_th late (s_h)', 'z', 'gap %', 'phi', 'kappa N/m', 'kappa_h N/m', 's_h',
           'cpu s/run', 'wall s/run']
    print('| ' + ' | '.join(hdr) + ' |')
    print('|' + '---|' * len(hdr))
    shear_keys = sorted(k for k in groups if k[0] == 'shear')
    for k in shear_keys:
        g = groups[k]
        S = lambda key: [r['sum'].get(key, float('nan')) for r in g]
        W = lambda key: [mean_sd([y.get(key, NAN) for y in r['yield'] if y['wet'] == 1])[0] for r in g]
        cells = [f'{k[1]:g}', f'{k[2]:g}', f'{k[3]:g}', k[4], f'{k[5]:g}',
                 ','.join(str(r['seed']) for r in sorted(g, key=lambda r: r['seed'])),
                 fmt(*mean_sd(W('s'))[:2], 4),
                 fmt(*mean_sd(S('c_peak_Pa'))[:2]), fmt(*mean_sd(S('mu_wet_peak'))[:2]),
                 fmt(*mean_sd(S('ratio_c_peak_c_th_peak_mu'))[:2]), fmt(*mean_sd(S('ratio_c_peak_c_th_peak_mu_s1'))[:2]),
                 fmt(*mean_sd(S('ratio_c_peak_c_th_peak_mu_h'))[:2]),
                 fmt(*mean_sd(S('c_Pa'))[:2]), fmt(*mean_sd(S('mu_wet'))[:2]),
                 fmt(*mean_sd(S('ratio_c_c_th'))[:2]), fmt(*mean_sd(S('ratio_c_c_th_s1'))[:2]),
                 fmt(*mean_sd(S('ratio_c_c_th_h'))[:2]),
                 fmt(*mean_sd(W('z'))[:2]), fmt(*mean_sd([100 * x for x in W('gap_fraction')])[:2]),
                 fmt(*mean_sd(W('phi'))[:2], 4), fmt(*mean_sd(W('kappa_N_per_m'))[:2], 4),
                 fmt(*mean_sd(W('kappa_h_N_per_m'))[:2], 4), fmt(*mean_sd(W('s_h'))[:2], 4),
                 fmt(*mean_sd([r['cpu'] for r in g])[:2]), fmt(*mean_sd([r['wall'] for r in g])[:2])]
        print('| ' + ' | '.join(cells) + ' |')

    if dat:
        with open(dat + '_ratio.dat', 'w') as f:
            f.write('# size_ratio s c/c_th_peak(s) sd c/c_th_peak(s=1) sd seeds  (gravity on, V_b/(<d>/2)^3 = 5e-4)\n')
            for k in shear_keys:
                if k[2] != 5e-4 or k[3] == 0 or k[4] != 'soulie':
                    continue
                g = groups[k]
                a = mean_sd([r['sum']['ratio_c_peak_c_th_peak_mu'] for r in g])
                b = mean_sd([r['sum']['ratio_c_peak_c_th_peak_mu_s1'] for r in g])
                sv = mean_sd([r['yield'][0]['s'] for r in g])[0]
                f.write(f'{k[1]:g} {sv:.4f} {a[0]:.4f} {a[1] if a[2] > 1 else 0:.4f} {b[0]:.4f} '
                        f'{b[1] if b[2] > 1 else 0:.4f} {a[2]}\n')
        with open(dat + '_water.dat', 'w') as f:
            f.write('# vratio seed z gap_fraction c_peak_Pa c_th_peak_Pa(s) mu_peak kappa_N_per_m  (size ratio 2, gravity on)\n')
            for r in sorted(runs, key=lambda r: (r['vratio'], r['seed'])):
                if r['mode'] != 'shear' or r['ratio'] != 2 or r['g'] == 0 or r['law'] != 'soulie':
                    continue
                W = lambda key: mean_sd([y[key] for y in r['yield'] if y['wet'] == 1])[0]
                f.write(f"{r['vratio']:g} {r['seed']} {W('z'):.4f} {W('gap_fraction'):.4f} {r['sum']['c_peak_Pa']:.3f} "
                        f"{r['sum']['c_th_peak_Pa']:.3f} {r['sum']['mu_wet_peak']:.4f} {W('kappa_N_per_m'):.5f}\n")

    dry = [r for r in runs if r['mode'] == 'shear' and r['dry']]
    if dry:
        print()
        print('## Friction wet against dry (the same packings; configurations run with the dry shears)')
        print()
        print('| size ratio | V_b/(<d>/2)^3 | g m/s^2 | seeds | mu peak wet | mu peak dry | mu late wet | mu late dry | c peak dry Pa | c late dry Pa |')
        print('|---|---|---|---|---|---|---|---|---|---|')
        dg = {}
        for r in dry:
            dg.setdefault((r['ratio'], r['vratio'], r['g']), []).append(r)
        for k in sorted(dg):
            g = dg[k]
            S = lambda key: [r['sum'].get(key, float('nan')) for r in g]
            print(f'| {k[0]:g} | {k[1]:g} | {k[2]:g} | ' + ','.join(str(r['seed']) for r in sorted(g, key=lambda r: r['seed']))
                  + ' | ' + ' | '.join(fmt(*mean_sd(S(q))[:2]) for q in
                                       ('mu_wet_peak', 'mu_dry_peak', 'mu_wet', 'mu_dry', 'c_dry_peak_Pa', 'c_dry_Pa')) + ' |')

    # gravity on against off, seed by seed (the runs that change only gravity)
    pairs = []
    for r in runs:
        if r['mode'] == 'shear' and r['g'] == 0:
            for q in runs:
                if (q['mode'] == 'shear' and q['g'] > 0 and q['ratio'] == r['ratio'] and q['vratio'] == r['vratio']
                        and q['seed'] == r['seed'] and q['law'] == r['law'] and q['grow'] == r['grow']):
                    pairs.append((q, r))
    if pairs:
        print()
        print('## Gravity on against off (only gravity changed), per seed')
        print()
        print('| seed | size ratio | gap % on | gap % off | z on | z off | phi on | phi off | c/c_th peak (s) on | off | mu peak on | off |')
        print('|---|---|---|---|---|---|---|---|---|---|---|---|')
        for q, r in sorted(pairs, key=lambda p: p[0]['seed']):
            W = lambda x, key: mean_sd([y[key] for y in x['yield'] if y['wet'] == 1])[0]
            print(f"| {q['seed']} | {q['ratio']:g} | {100 * W(q, 'gap_fraction'):.1f} | {100 * W(r, 'gap_fraction'):.1f} | "
                  f"{W(q, 'z'):.3f} | {W(r, 'z'):.3f} | {W(q, 'phi'):.4f} | {W(r, 'phi'):.4f} | "
                  f"{q['sum']['ratio_c_peak_c_th_peak_mu']:.3f} | {r['sum']['ratio_c_peak_c_th_peak_mu']:.3f} | "
                  f"{q['sum']['mu_wet_peak']:.3f} | {r['sum']['mu_wet_peak']:.3f} |")

    tens = [r for r in runs if r['mode'] == 'tension']
    if tens:
        print()
        print('## Tension of the same packings: c = mu sigma_t (Sec. 1)')
        print()
        print('| seed | size ratio | V_b/(<d>/2)^3 | sigma_t Pa | sigma_t/sigma_th (s) | c/mu peak line Pa (g on) | c/mu late line Pa | cpu s |')
        print('|---|---|---|---|---|---|---|---|')
        for t in sorted(tens, key=lambda r: (r['ratio'], r['vratio'], r['seed'])):
            sh = [q for q in runs if q['mode'] == 'shear' and q['ratio'] == t['ratio'] and q['vratio'] == t['vratio']
                  and q['seed'] == t['seed'] and q['g'] > 0 and q['law'] == t['law'] and q['grow'] == t['grow']]
            cp = sh[0]['sum']['c_peak_Pa'] / sh[0]['sum']['mu_wet_peak'] if sh else float('nan')
            cl = sh[0]['sum']['c_Pa'] / sh[0]['sum']['mu_wet'] if sh else float('nan')
            print(f"| {t['seed']} | {t['ratio']:g} | {t['vratio']:g} | {t['sum']['sigma_t_Pa']:.1f} | "
                  f"{t['sum']['ratio_sigma_t_sigma_th']:.3f} | {cp:.1f} | {cl:.1f} | {t['cpu']:.0f} |")

    exact = [r for r in runs if r['mode'] == 'shear' and r['law'] == 'exact']
    if exact:
        print()
        print('## Exact law (tabulated Young-Laplace) beside Soulie, per run (the Soulie run of the same size ratio, '
              'seed, bridge volume and gravity; Soulie refuses size ratio 10)')
        print()
        print('| size ratio | seed | law | growth steps | c peak Pa | mu peak | c/c_th peak (s) | (s=1) | (s_h) | '
              'kappa N/m | kappa_h N/m | z | gap % | phi | cpu s |')
        print('|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|')
        for x in sorted(exact, key=lambda r: (r['ratio'], r['seed'])):
            twins = [q for q in runs if q['mode'] == 'shear' and q['law'] == 'soulie' and q['ratio'] == x['ratio']
                     and q['seed'] == x['seed'] and q['vratio'] == x['vratio'] and q['g'] == x['g']]
            for r in [x] + twins:
                W = lambda key: mean_sd([y.get(key, NAN) for y in r['yield'] if y['wet'] == 1])[0]
                f = lambda v, d=3: '-' if math.isnan(v) else f'{v:.{d}f}'
                S = r['sum']
                print(f"| {r['ratio']:g} | {r['seed']} | {r['law']} | {r['grow']} | {S['c_peak_Pa']:.1f} | "
                      f"{S['mu_wet_peak']:.3f} | {S['ratio_c_peak_c_th_peak_mu']:.3f} | "
                      f"{S['ratio_c_peak_c_th_peak_mu_s1']:.3f} | {f(S.get('ratio_c_peak_c_th_peak_mu_h', NAN))} | "
                      f"{W('kappa_N_per_m'):.4f} | {f(W('kappa_h_N_per_m'), 4)} | {W('z'):.3f} | "
                      f"{100 * W('gap_fraction'):.1f} | {W('phi'):.4f} | {r['cpu']:.0f} |")

    print()
    print('## Runs')
    print()
    for r in runs:
        print(f"{r['name']}: {r['cmd']} ({r['wall']:.0f} s wall, {r['cpu']:.0f} s CPU)")


if __name__ == '__main__':
    main()
