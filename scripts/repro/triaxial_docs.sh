#!/usr/bin/env bash
# Regenerates the committed data of docs/examples/triaxial.md: the default run
# (2,000 spheres, sigma_3 = 10 kPa, dry and S = 100 kPa) and the suction sweep
# (500 spheres, sigma_3 = 10 and 40 kPa, dry and S = 20, 100, 700 kPa).
#
#   scripts/repro/triaxial_docs.sh [BIN]
#
# BIN: the triaxial program (default build/dev/examples/triaxial). Each run writes into
# a temporary folder; its files replace those in docs/examples only when it has
# finished (triaxial_summary.txt, triaxial_dry.csv, triaxial_wet.csv, the PNGs;
# triaxial_sweep.txt, triaxial_sweep.csv, triaxial_sweep.png), with
# triaxial_<run>.cmd holding the command, the commit and the wall and CPU seconds.
# A run whose .cmd names the current commit is skipped. NICE: default 10.
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
bin=${1:-$here/build/dev/examples/triaxial}
doc=$here/docs/examples
commit=$(git -C "$here" rev-parse --short HEAD)
run() {  # name, then the program's options
  local name=$1; shift
  if [ -f "$doc/triaxial_$name.cmd" ] && grep -q "^commit: $commit" "$doc/triaxial_$name.cmd"; then
    echo "skip $name (done at $commit)"; return
  fi
  local tmp; tmp=$(mktemp -d "$doc/.tmp-$name-XXXX")
  echo "run $name: triaxial $* --quiet"
  /usr/bin/time -f "%e %U" -o "$tmp/time" nice -n "${NICE:-10}" "$bin" "$@" --quiet --out "$tmp" > "$tmp/stdout"
  read -r wall cpu < "$tmp/time"
  printf 'command: triaxial %s --quiet --out DIR\ncommit: %s\ndate: %s\nwall_s: %s\ncpu_s: %s\n' \
    "$*" "$commit" "$(date -u +%FT%TZ)" "$wall" "$cpu" > "$tmp/cmd"
  if [ "$name" = default ]; then
    mv "$tmp/summary.txt" "$doc/triaxial_summary.txt"
    mv "$tmp/triaxial_dry.csv" "$tmp/triaxial_wet.csv" "$doc/data/"
    for f in triaxial_stress.png triaxial_fabric.png; do [ -f "$tmp/$f" ] && mv "$tmp/$f" "$doc/"; done
  else
    mv "$tmp/sweep.csv" "$doc/triaxial_sweep.csv"
    mv "$tmp/sweep.txt" "$doc/triaxial_sweep.txt"
    [ -f "$tmp/triaxial_sweep.png" ] && mv "$tmp/triaxial_sweep.png" "$doc/"
  fi
  mv "$tmp/cmd" "$doc/triaxial_$name.cmd"
  rm -rf "$tmp"
  echo "done $name: ${wall} s wall, ${cpu} s CPU"
}
mkdir -p "$doc/data"
run default
run sweep --sweep
