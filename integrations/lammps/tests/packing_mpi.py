#!/usr/bin/env python3
"""A wet settling packing of 2352 polydisperse spheres (examples/wet_packing.in), run
serially and on two MPI ranks: the same bridges, contacts, formations and ruptures at
every output step, forces, films and kinetic energy equal to round-off, and the liquid
(films + bridges over all ranks) conserved to 1e-12 relative over a run with many
ruptures. The references are the other run and the initial liquid, never the style.

usage: packing_mpi.py PENDULAR_LMP INPUT MPIEXEC WORKDIR [suction]
  suction: a smaller scene (8 x 8 x 4 sites, 2000 steps) at constant suction (law
  gorge, 2000 Pa), where films + bridges - drawn from the reservoir is conserved."""
import os
import subprocess
import sys

lmp, inp, mpiexec, work = sys.argv[1:5]
suction = len(sys.argv) > 5 and sys.argv[5] == "suction"
os.makedirs(work, exist_ok=True)
steps, every = (2000, 500) if suction else (6000, 500)
scene = (["-var", "nx", "8", "-var", "nz", "4", "-var", "cap", "gorge gamma 0.072 theta_deg 10 suction 2000"]
         if suction else [])
common = ["-in", inp, "-var", "steps", str(steps), "-var", "every", str(every), "-var", "v0", "0.5",
          "-var", "dump", "1", "-var", "dumpevery", "1000", "-log", "none", "-echo", "none"] + scene


def run(cmd, dump):
    out = subprocess.run(cmd + common + ["-var", "dumpfile", dump], cwd=work, capture_output=True, text=True,
                         timeout=300)
    if out.returncode != 0:
        sys.exit("run failed: %s\n%s\n%s" % (" ".join(cmd), out.stdout[-3000:], out.stderr[-3000:]))
    rows, on = [], False
    for line in out.stdout.splitlines():
        w = line.split()
        if w[:2] == ["Step", "Atoms"]:
            on = True
            continue
        if on:
            if not w or not w[0].isdigit():
                on = False
                continue
            rows.append([float(x) for x in w])
    snaps = {}  # step -> {id: [x y z vx vy vz fx fy fz film]}
    with open(os.path.join(work, dump)) as f:
        lines = f.read().splitlines()
    n = 0
    while n < len(lines):
        step, count = int(lines[n + 1]), int(lines[n + 3])
        snaps[step] = {int(l.split()[0]): [float(x) for x in l.split()[1:]] for l in lines[n + 9:n + 9 + count]}
        n += 9 + count
    return rows, snaps


serial = run([lmp], "serial.dump")
mpi = run([mpiexec, "-np", "2", "--allow-run-as-root", "--oversubscribe", lmp], "mpi.dump")
fails = 0


def check(ok, what):
    global fails
    print(("ok   " if ok else "FAIL ") + what)
    fails += 0 if ok else 1


(rs, a_s), (rm, a_m) = serial, mpi
check(len(rs) == len(rm) == steps // every + 1, "thermo rows: %d and %d" % (len(rs), len(rm)))
# columns: step atoms ke bridges contacts formed ruptured liquid negative-films films
for r1, r2 in zip(rs, rm):
    check(r1[3:7] == r2[3:7], "step %d: bridges, contacts, formed, ruptured %s vs %s" % (r1[0], r1[3:7], r2[3:7]))
ke = max(abs(r1[2] - r2[2]) / r1[2] for r1, r2 in zip(rs, rm))
check(ke < 1e-10, "kinetic energy, serial vs 2 ranks: max relative difference %.3g (< 1e-10)" % ke)
for name, rows in (("serial", rs), ("2 ranks", rm)):
    L0 = rows[0][7]
    drift = max(abs(r[7] - L0) / L0 for r in rows)
    check(drift < 1e-12, "%s: liquid (films + bridges - drawn) conserved, max relative drift %.3g (< 1e-12)" % (name, drift))
check(all(r[8] == 0 for r in rs + rm), "no negative film in either run")
ruptures = rs[-1][6]
check(ruptures >= 100, "ruptures in the run: %d (>= 100)" % ruptures)
check(rs[-1][1] >= (256 if suction else 2000), "spheres: %d" % rs[-1][1])
check(sorted(a_s) == sorted(a_m), "dumps at the same steps: %s" % sorted(a_s))
# The style's film total against the per-atom films LAMMPS carries (the dump), at
# every dumped step: the films the style sums are the ones that migrate.
for name, rows, snaps in (("serial", rs, a_s), ("2 ranks", rm, a_m)):
    by_step = {int(r[0]): r[9] for r in rows}
    worst = max(abs(sum(v[9] for v in snaps[k].values()) - by_step[k]) / by_step[k] for k in snaps)
    check(worst < 1e-12, "%s: sum of the dumped films = the style's film total, max relative difference %.3g "
          "(< 1e-12)" % (name, worst))
# Round-off of the force sums (their order differs between 1 and 2 ranks) grows along
# the trajectory, as in any granular run: tight early, looser later.
for step in sorted(a_s):
    if step == 0:
        continue
    s1, s2 = a_s[step], a_m[step]
    fmax = max(max(abs(c) for c in v[6:9]) for v in s1.values())
    df = max(max(abs(s1[i][c] - s2[i][c]) for c in range(6, 9)) for i in s1) / fmax
    dx = max(max(abs(s1[i][c] - s2[i][c]) for c in range(0, 3)) for i in s1)
    dfilm = max(abs(s1[i][9] - s2[i][9]) for i in s1)
    tol_f, tol_x = (1e-11, 1e-15) if step <= 1000 else (1e-5, 1e-9)
    check(df < tol_f and dx < tol_x and dfilm < 1e-24,
          "step %d: forces max |f_1 - f_2| / max |f| = %.3g (< %g), positions %.3g m (< %g), films %.3g m^3 "
          "(< 1e-24)" % (step, df, tol_f, dx, tol_x, dfilm))
print("packing_mpi: %d check(s) failed" % fails if fails else "packing_mpi: all checks passed")
sys.exit(1 if fails else 0)
