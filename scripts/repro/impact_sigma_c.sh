#!/usr/bin/env bash
# More cohesive stresses for the 400-sphere sweep of [AgglomerateImpact]
# (agglomerate_impact --sweep: gamma 2.3 and 9.3 N/m, i.e. sigma_c = 8 and 32 kPa):
# gamma = 4.64 and 1.16 N/m (sigma_c = 16 and 4 kPa; the capillary laws stop at 10 N/m, so
# the paper's 74 kPa is out of reach) at the sweep's four (eta, v0)
# and its packing (400 spheres, seed 1), both bond types, so that Z and Z_lost have four
# sigma_c per curve (docs/reproduction.md A30, A31).
#
#   scripts/repro/impact_sigma_c.sh [BIN [OUT]]
#
# BIN: the program (default build/dev/examples/agglomerate_impact); OUT: result folder
# (default docs/examples/data/impact-sigma-c). Each configuration writes OUT/<name>.csv
# (summary.csv, one row per bond type) and OUT/<name>.cmd (command, commit, wall and
# CPU seconds), moved into place only when the run has finished; a configuration whose
# .csv exists is skipped. Environment: NICE (default 10), NO_START_AFTER, ONLY (as in
# impact_study.sh).
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
bin=${1:-$here/build/dev/examples/agglomerate_impact}
out=${2:-$here/docs/examples/data/impact-sigma-c}
mkdir -p "$out"
commit=$(git -C "$here" rev-parse --short HEAD 2>/dev/null || echo unknown)
. "$here/scripts/repro/study_common.sh"
deadline=$(study_deadline)

for g in 4.64 1.16; do
  for e in 0.05 0.5; do
    for v in 1 4; do
      name="g$g-eta$e-v$v"
      study_skip "$name" "$deadline" && continue
      [ -f "$out/$name.csv" ] && { echo "skip $name (done)"; continue; }
      tmp="$out/.tmp-$name"
      rm -rf "$tmp"; mkdir -p "$tmp"
      args=(--n 400 --seed 1 --gamma "$g" --eta "$e" --v0 "$v")
      cmd="agglomerate_impact ${args[*]} --out DIR"
      echo "run $name: $cmd"
      /usr/bin/time -f "%e %U" -o "$tmp/time" nice -n "${NICE:-10}" "$bin" "${args[@]}" --out "$tmp/run" \
        > "$tmp/stdout" 2> "$tmp/stderr"
      read -r wall cpu < "$tmp/time"
      printf 'command: %s\ncommit: %s (plus the working tree at the time)\ndate: %s\nwall_s: %s\ncpu_s: %s\n' \
        "$cmd" "$commit" "$(date -u +%FT%TZ)" "$wall" "$cpu" > "$tmp/cmd"
      mv "$tmp/cmd" "$out/$name.cmd"
      mv "$tmp/run/summary.csv" "$out/$name.csv"
      rm -rf "$tmp"
      echo "done $name: ${wall} s wall, ${cpu} s CPU"
    done
  done
done
