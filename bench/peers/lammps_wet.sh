#!/usr/bin/env bash
# bench/peers/lammps_wet.sh -- what wet contacts cost inside LAMMPS: the peer scene of
# bench/dem_throughput (bench/peers/dem_scene.in) run by LAMMPS dry (gran/hooke/history)
# and wet (pair style pendular: Willett + lubrication + films, integrations/lammps), by
# pendular's own stepper dry and wet, all in one run; then the speed-up from 1 to 2 MPI
# ranks on the ~40,000-sphere version of the scene, dry and wet.
#
# usage: bench/peers/lammps_wet.sh PENDULAR_LMP [DEM_THROUGHPUT] [dense_steps] [loose_steps]
#                                  [repetitions] [big_steps]
#   PENDULAR_LMP: the driver built by integrations/lammps (build/<preset>/integrations/lammps/
#   pendular-lmp); it runs gran/hooke/history too, so both LAMMPS cases use one binary.
#   DEM_THROUGHPUT: build/bench/bench/dem_throughput (cmake --preset bench); "-" skips it.
# Rates: particle-steps per second of wall time (LAMMPS: its "Loop time"), best of
# `repetitions` runs (default 3) per case, the cases alternated within each repetition so
# that all see the same load. The 40k runs are dense (the costlier state) with big_steps
# (default 300) steps; the speed-up is (1-rank loop time) / (2-rank loop time). Needs two
# idle cores: on a shared machine the speed-up reads low.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
lmp=${1:?usage: lammps_wet.sh PENDULAR_LMP [DEM_THROUGHPUT] [dense_steps] [loose_steps] [reps] [big_steps]}
bin=${2:-$root/build/bench/bench/dem_throughput}
dense_steps=${3:-2000}
loose_steps=${4:-20000}
reps=${5:-3}
big_steps=${6:-300}
[ -x "$lmp" ] || { echo "lammps_wet.sh: $lmp is not an executable (build integrations/lammps)" >&2; exit 1; }
lmp=$(cd "$(dirname "$lmp")" && pwd)/$(basename "$lmp")  # the runs start in a scratch directory
if [ "$bin" != - ] && [ ! -x "$bin" ]; then
  echo "lammps_wet.sh: $bin not built (cmake --preset bench; cmake --build build/bench --target dem_throughput)" >&2
  exit 1
fi
mpi=(mpirun -np 2)
[ "$(id -u)" = 0 ] && mpi+=(--allow-run-as-root)
mpi+=(--oversubscribe)

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
run_lmp() {  # log model state steps size [mpi...]
  local log=$1 model=$2 state=$3 steps=$4 size=$5
  shift 5
  (cd "$work" && "$@" "$lmp" -in "$here/dem_scene.in" -var state "$state" -var steps "$steps" \
    -var model "$model" -var size "$size" -log none -screen "$work/$log" > /dev/null)
}

for r in $(seq 1 "$reps"); do
  if [ "$bin" != - ]; then
    "$bin" --dense-steps="$dense_steps" --loose-steps="$loose_steps" \
      --benchmark_out="$work/pendular_$r.json" --benchmark_out_format=json > /dev/null 2>&1
  fi
  for state in dense loose; do
    steps=$dense_steps
    [ "$state" = loose ] && steps=$loose_steps
    for model in dry wet; do run_lmp "lmp_${model}_${state}_$r.log" "$model" "$state" "$steps" 1; done
  done
  for model in dry wet; do
    run_lmp "big_${model}_1_$r.log" "$model" dense "$big_steps" 4
    run_lmp "big_${model}_2_$r.log" "$model" dense "$big_steps" 4 "${mpi[@]}"
  done
done

/usr/bin/python3 - "$work" "$reps" "$bin" "$dense_steps" "$loose_steps" <<'PY'
import json, re, sys
work, reps, have_pendular = sys.argv[1], int(sys.argv[2]), sys.argv[3] != "-"
steps = {"dense": int(sys.argv[4]), "loose": int(sys.argv[5])}

def loop(path):
    txt = open(path).read()
    m = re.search(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms", txt)
    if not m:
        sys.exit(f"lammps_wet.sh: no loop time in {path}:\n{txt[-2000:]}")
    return float(m.group(1)), int(m.group(3)) * int(m.group(4))

def best(name):
    return min(loop(f"{work}/{name}_{r}.log") for r in range(1, reps + 1))

print(f"== LAMMPS, peer scene (best of {reps}; dense {steps['dense']} steps, loose {steps['loose']} steps)")
lam = {}
for state in ("dense", "loose"):
    for model in ("dry", "wet"):
        t, ps = best(f"lmp_{model}_{state}")
        lam[state, model] = (t, ps)
        what = "gran/hooke/history" if model == "dry" else "pendular (willett + lubrication)"
        print(f"{state} {model}: {ps / t:.3g} particle-steps/s  [{what}]")
    print(f"{state} wet/dry cost ratio (LAMMPS): {lam[state, 'wet'][0] / lam[state, 'dry'][0]:.2f}")
if have_pendular:
    own = {}
    for r in range(1, reps + 1):
        for b in json.load(open(f"{work}/pendular_{r}.json"))["benchmarks"]:
            name = b["name"].split("/")[0]
            t = b["real_time"] / 1e3
            if name not in own or t < own[name][0]:
                own[name] = (t, b["particle_steps"] * t)
    print(f"== pendular's stepper, same scene (best of {reps})")
    for state in ("dense", "loose"):
        for model in ("dry", "wet"):
            t, ps = own[f"{state} {model}"]
            lt, lps = lam[state, model]
            print(f"{state} {model}: {ps / t:.3g} particle-steps/s, {(ps / t) / (lps / lt):.2f}x LAMMPS {model}")
        print(f"{state} wet/dry cost ratio (pendular): {own[state + ' wet'][0] / own[state + ' dry'][0]:.2f}")
print(f"== 1 -> 2 MPI ranks, dense, ~40,000 spheres (best of {reps})")
for model in ("dry", "wet"):
    t1, ps = best(f"big_{model}_1")
    t2, _ = best(f"big_{model}_2")
    print(f"{model}: {ps / t1:.3g} -> {ps / t2:.3g} particle-steps/s, speed-up {t1 / t2:.2f}x")
PY
