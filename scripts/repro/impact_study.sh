#!/usr/bin/env bash
# Resumable sample-size and size-distribution study of [AgglomerateImpact]
# (docs/reproduction.md, docs/examples/agglomerate-impact.md).
#
#   scripts/repro/impact_study.sh [BIN [OUT]]
#
# Every configuration is the default point of agglomerate_impact (gamma 4.64 N/m,
# eta 0.1 Pa s, v0 4 m/s, both bond types) and changes one thing only: the number of
# spheres N, the size distribution (diameters uniform by number or by volume) or the
# packing's seed; n4000-ic changes v0 with N so that I_c (Eq. 14) stays that of n2000. In order (cheap first, so an interrupted study still has a series):
#   n1000 n2000 n4000      by number, seed 1
#   v2000                  by volume, seed 1
#   n2000-s2 v2000-s2      seed 2: the scatter between packings
#   n8000 v8000            the largest size, by number and by volume
#   n4000-ic               v0 = 4.896 m/s: the I_c of n2000 (0.1007) at 4,000 spheres
#   n4000-s2               seed 2 at 4,000
#   n2000-s3 v2000-s3      seed 3
#   v4000 n4000-s3 v4000-s2
#   n31470-rev n31470-irr  the paper's 31,470 spheres, one bond type each (so two
#                          instances with ONLY filters use both cores)
#   n31470-rev-v8 n31470-irr-v8  the same at v0 = 8 m/s: a second I_c at the paper's size
#   n31470-rev-v6 n31470-irr-v6  v0 = 6 m/s: a third
# BIN: the program (default build/dev/examples/agglomerate_impact); OUT: result folder
# (default docs/examples/data/impact-study). Each configuration writes OUT/<name>.csv
# (summary.csv: one row per bond type), OUT/<name>.txt (the program's stdout),
# OUT/<name>-series-{reversible,irreversible}.csv.gz (the time series) and OUT/<name>.cmd
# (command, commit, wall and CPU seconds), each moved into place only when the run has
# finished; a configuration whose .txt exists is skipped, so the study resumes where it
# stopped. Environment: NICE (default 10), NO_START_AFTER (HH:MM UTC; no configuration
# starts after its next occurrence), ONLY (an extended regex: only matching names run).
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
bin=${1:-$here/build/dev/examples/agglomerate_impact}
out=${2:-$here/docs/examples/data/impact-study}
mkdir -p "$out"
commit=$(git -C "$here" rev-parse --short HEAD 2>/dev/null || echo unknown)
. "$here/scripts/repro/study_common.sh"
deadline=$(study_deadline)

# one line per configuration: name spheres distribution seed [v0 m/s, - for 4] [bonds, default both]
configs() {
  echo "n1000 1000 number 1"
  echo "n2000 2000 number 1"
  echo "n4000 4000 number 1"
  echo "v2000 2000 volume 1"
  echo "n2000-s2 2000 number 2"
  echo "v2000-s2 2000 volume 2"
  echo "n8000 8000 number 1"
  echo "v8000 8000 volume 1"
  echo "n4000-ic 4000 number 1 4.896"
  echo "n4000-s2 4000 number 2"
  echo "n2000-s3 2000 number 3"
  echo "v2000-s3 2000 volume 3"
  echo "v4000 4000 volume 1"
  echo "n4000-s3 4000 number 3"
  echo "v4000-s2 4000 volume 2"
  echo "n31470-rev 31470 number 1 - reversible"
  echo "n31470-irr 31470 number 1 - irreversible"
  echo "n31470-rev-v8 31470 number 1 8 reversible"
  echo "n31470-irr-v8 31470 number 1 8 irreversible"
  echo "n31470-rev-v6 31470 number 1 6 reversible"
  echo "n31470-irr-v6 31470 number 1 6 irreversible"
}

configs | while read -r name n dist seed v0 bonds; do
  study_skip "$name" "$deadline" && continue
  [ -f "$out/$name.txt" ] && { echo "skip $name (done)"; continue; }
  tmp="$out/.tmp-$name"
  rm -rf "$tmp"; mkdir -p "$tmp"
  args=(--n "$n" --size-distribution "$dist" --seed "$seed")
  [ -n "$v0" ] && [ "$v0" != - ] && args+=(--v0 "$v0")
  [ -n "$bonds" ] && args+=(--bonds "$bonds")
  ran=${bonds:-reversible irreversible}; [ "$ran" = both ] && ran="reversible irreversible"
  cmd="agglomerate_impact ${args[*]} --out DIR"
  echo "run $name: $cmd ($(date -u +%H:%M))"
  /usr/bin/time -f "%e %U" -o "$tmp/time" nice -n "${NICE:-10}" "$bin" "${args[@]}" --out "$tmp/run" \
    > "$tmp/stdout" 2> "$tmp/stderr"
  read -r wall cpu < "$tmp/time"
  printf 'command: %s\ncommit: %s (plus the working tree at the time)\ndate: %s\nwall_s: %s\ncpu_s: %s\n' \
    "$cmd" "$commit" "$(date -u +%FT%TZ)" "$wall" "$cpu" > "$tmp/cmd"
  for b in $ran; do gzip -9n < "$tmp/run/series_$b.csv" > "$tmp/series-$b.csv.gz"; done
  for b in $ran; do mv "$tmp/series-$b.csv.gz" "$out/$name-series-$b.csv.gz"; done
  mv "$tmp/run/summary.csv" "$out/$name.csv"
  mv "$tmp/cmd" "$out/$name.cmd"
  mv "$tmp/stdout" "$out/$name.txt"
  rm -rf "$tmp"
  echo "done $name: ${wall} s wall, ${cpu} s CPU"
done
