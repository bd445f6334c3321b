#!/usr/bin/env bash
# Coulomb cohesion study ([CoulombCohesion], docs/reproduction.md rows C4-C15): the
# paper's route, direct shear at three normal stresses under gravity, c from the
# yield line, at several size ratios and seeds; a water-content sweep (bridge volume)
# at size ratio 2; runs changing only gravity (off) for the gap-bridge fraction; the
# same packings pulled apart (tension) for c = mu sigma_t.
#
#   scripts/repro/cohesion_study.sh [BIN [OUT]]
#
# BIN: the tensile_cohesion program (default build/dev/examples/tensile_cohesion);
# OUT: result folder (default docs/examples/data/cohesion-study). Each configuration
# writes OUT/<name>.txt (the program's output), OUT/<name>.yield.csv (yield points, shear),
# OUT/<name>.summary.csv and OUT/<name>.cmd (command, commit, wall and CPU seconds),
# each moved into place only when the run has finished; a configuration whose .txt
# exists is skipped, so the study resumes where it stopped. One run at a time.
# Environment: N (spheres sheared, default 2000), NICE (default 10), NO_START_AFTER
# (HH:MM UTC, its next occurrence from the start of the script, past midnight too;
# no configuration starts after it), ONLY (a regular expression: run only
# the configurations whose name matches).
# Table: /usr/bin/python3 scripts/repro/cohesion_table.py OUT
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
bin=${1:-$here/build/dev/examples/tensile_cohesion}
out=${2:-$here/docs/examples/data/cohesion-study}
n=${N:-2000}
mkdir -p "$out"
commit=$(git -C "$here" rev-parse --short HEAD 2>/dev/null || echo unknown)
. "$here/scripts/repro/study_common.sh"
stop_at=$(study_deadline)

# name mode size_ratio seed V_b/(<d>/2)^3 gravity_m_s2 dry(yes: the dry runs too)
#      [law(soulie, the default, or exact) [grow_steps(- : the default 20000)]]
# (tension: the packing of the shear configuration of that seed, pulled apart
# without gravity, for c = mu sigma_t)
# Soulie's fit (R2/R1 <= 4, V/R2^3 <= 1e-2 for the pair of the two smallest spheres)
# bounds the grid: V_b = 5e-4 (<d>/2)^3 at every size ratio (V/R2^3 = 7.8e-3 for the
# smallest pair at size ratio 4); size ratio 10 is outside the fit (see the docs page).
# The exact law (tabulated Young-Laplace, --law exact) covers size ratio 10; its runs
# (names with x) repeat size ratios 1 and 4 for the cross-check against Soulie. At size
# ratio 10 the default growth leaves a loose packing (solid fraction 0.53 after the
# pressure relief): its runs grow with 300000 steps (0.60); r4x-g3e5 changes only the
# growth steps at size ratio 4 (against r4x), for the effect of the preparation.
# Ordered so that a study stopped early has every kind of configuration for seed 1.
configs="
r2-s1        shear   2      1      5e-4   9.81   yes
r2-s1-g0     shear   2      1      5e-4   0      no
r1-s1        shear   1      1      5e-4   9.81   no
r4-s1        shear   4      1      5e-4   9.81   no
v1e-4-s1     shear   2      1      1e-4   9.81   no
v2.5e-3-s1   shear   2      1      2.5e-3 9.81   no
r2-s2        shear   2      2      5e-4   9.81   yes
r1-s2        shear   1      2      5e-4   9.81   no
r4-s2        shear   4      2      5e-4   9.81   no
r2-s3        shear   2      3      5e-4   9.81   yes
r1-s3        shear   1      3      5e-4   9.81   no
r4-s3        shear   4      3      5e-4   9.81   no
t-r2-s1      tension 2      1      5e-4   0      no
t-r2-s2      tension 2      2      5e-4   0      no
t-r2-s3      tension 2      3      5e-4   0      no
v1e-4-s2     shear   2      2      1e-4   9.81   no
v2.5e-3-s2   shear   2      2      2.5e-3 9.81   no
v1e-4-s3     shear   2      3      1e-4   9.81   no
v2.5e-3-s3   shear   2      3      2.5e-3 9.81   no
v1e-5-s1     shear   2      1      1e-5   9.81   no
v1e-5-s2     shear   2      2      1e-5   9.81   no
v1e-5-s3     shear   2      3      1e-5   9.81   no
r2-s2-g0     shear   2      2      5e-4   0      no
r2-s3-g0     shear   2      3      5e-4   0      no
r1-s4        shear   1      4      5e-4   9.81   no
r2-s4        shear   2      4      5e-4   9.81   no
r4-s4        shear   4      4      5e-4   9.81   no
r1-s5        shear   1      5      5e-4   9.81   no
r2-s5        shear   2      5      5e-4   9.81   no
r4-s5        shear   4      5      5e-4   9.81   no
v1e-4-s4     shear   2      4      1e-4   9.81   no
v2.5e-3-s4   shear   2      4      2.5e-3 9.81   no
v1e-4-s5     shear   2      5      1e-4   9.81   no
v2.5e-3-s5   shear   2      5      2.5e-3 9.81   no
v1e-5-s4     shear   2      4      1e-5   9.81   no
v1e-5-s5     shear   2      5      1e-5   9.81   no
r10x-s1      shear   10     1      5e-4   9.81   no     exact  300000
r10x-s2      shear   10     2      5e-4   9.81   no     exact  300000
r4x-s1       shear   4      1      5e-4   9.81   no     exact  -
r1x-s1       shear   1      1      5e-4   9.81   no     exact  -
r10x-s3      shear   10     3      5e-4   9.81   no     exact  300000
r4x-s2       shear   4      2      5e-4   9.81   no     exact  -
r4x-g3e5-s1  shear   4      1      5e-4   9.81   no     exact  300000
r10x-s4      shear   10     4      5e-4   9.81   no     exact  300000
r10x-s5      shear   10     5      5e-4   9.81   no     exact  300000
r1x-s2       shear   1      2      5e-4   9.81   no     exact  -
"
echo "$configs" | while read -r name mode ratio seed vr g dry law grow; do
  [ -z "$name" ] && continue
  study_skip "$name" "$stop_at" && continue
  [ -f "$out/$name.txt" ] && { echo "skip $name (done)"; continue; }
  tmp="$out/.tmp-$name"
  rm -rf "$tmp"; mkdir -p "$tmp"
  if [ "$mode" = shear ]; then
    args=(--mode shear --n-shear "$n" --size-ratio "$ratio" --seed "$seed" --vratio "$vr" --gravity "$g"
          --sigma-n 200,400,800)
  else
    args=(--mode tension --n "$n" --size-ratio "$ratio" --seed "$seed" --vratio "$vr")
  fi
  [ "$dry" = yes ] || args+=(--no-dry)
  [ -n "$law" ] && [ "$law" != soulie ] && args+=(--law "$law")
  [ -n "$grow" ] && [ "$grow" != - ] && args+=(--grow-steps "$grow")
  cmd="tensile_cohesion ${args[*]} --out DIR"
  echo "run $name: $cmd"
  /usr/bin/time -f "%e %U" -o "$tmp/time" nice -n "${NICE:-10}" "$bin" "${args[@]}" --out "$tmp" \
    > "$tmp/stdout" 2> "$tmp/stderr"
  read -r wall cpu < "$tmp/time"
  printf 'command: %s\ncommit: %s (plus the working tree at the time)\ndate: %s\nwall_s: %s\ncpu_s: %s\n' \
    "$cmd" "$commit" "$(date -u +%FT%TZ)" "$wall" "$cpu" > "$tmp/cmd"
  if [ "$mode" = shear ]; then mv "$tmp/yield_points.csv" "$out/$name.yield.csv"; fi
  mv "$tmp/tensile_summary.csv" "$out/$name.summary.csv"
  mv "$tmp/cmd" "$out/$name.cmd"
  mv "$tmp/stdout" "$out/$name.txt"
  rm -rf "$tmp"
  echo "done $name: ${wall} s wall, ${cpu} s CPU"
done
