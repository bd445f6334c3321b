#!/usr/bin/env bash
# Triaxial friction-limit study ([CriticalStateDEM], docs/reproduction.md): the same
# packings sheared wet with the Coulomb limit counting only the contact force
# (--friction-limit contact) and counting the capillary pull too (the library
# default, contact_capillary_viscous; no lubrication in this scene, so it is
# contact_capillary), plus the dry shear at each confining stress.
#
#   scripts/repro/triaxial_friction_limit.sh [BIN [OUT]]
#
# BIN: the triaxial program (default build/dev/examples/triaxial); OUT: result folder
# (default docs/examples/data/triaxial-friction-limit). Each configuration writes
# OUT/<name>.txt (the program's summary), OUT/<name>.csv (the shear rows) and
# OUT/<name>.cmd (command, commit, wall and CPU seconds), each moved into place only
# when the run has finished; a configuration whose .txt exists is skipped, so the
# study resumes where it stopped. Environment: N (spheres, default 4000), NICE
# (default 10), NO_START_AFTER (HH:MM UTC; no configuration starts after it).
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
bin=${1:-$here/build/dev/examples/triaxial}
out=${2:-$here/docs/examples/data/triaxial-friction-limit}
n=${N:-4000}
mkdir -p "$out"
commit=$(git -C "$here" rev-parse --short HEAD 2>/dev/null || echo unknown)

# name confining_kPa suction_kPa limit (suction 0 = dry; the limit is then irrelevant)
configs="
s10-dry        10 0   -
s10-S20-cc     10 20  contact_capillary_viscous
s10-S20-c      10 20  contact
s10-S700-cc    10 700 contact_capillary_viscous
s10-S700-c     10 700 contact
s40-dry        40 0   -
s40-S20-cc     40 20  contact_capillary_viscous
s40-S20-c      40 20  contact
s40-S700-cc    40 700 contact_capillary_viscous
s40-S700-c     40 700 contact
s10-S100-cc    10 100 contact_capillary_viscous
s10-S100-c     10 100 contact
s40-S100-cc    40 100 contact_capillary_viscous
s40-S100-c     40 100 contact
s100-dry      100 0   -
s100-S20-cc   100 20  contact_capillary_viscous
s100-S20-c    100 20  contact
s100-S700-cc  100 700 contact_capillary_viscous
s100-S700-c   100 700 contact
"
echo "$configs" | while read -r name conf suc lim; do
  [ -z "$name" ] && continue
  [ -f "$out/$name.txt" ] && { echo "skip $name (done)"; continue; }
  if [ -n "${NO_START_AFTER:-}" ] && [[ "$(date -u +%H:%M)" > "$NO_START_AFTER" ]]; then
    echo "stop: $(date -u +%H:%M) is after NO_START_AFTER=$NO_START_AFTER"; break
  fi
  tmp="$out/.tmp-$name"
  rm -rf "$tmp"; mkdir -p "$tmp"
  if [ "$suc" = 0 ]; then args=(--n "$n" --confining "$conf" --dry)
  else args=(--n "$n" --confining "$conf" --suction "$suc" --wet-only --friction-limit "$lim"); fi
  cmd="triaxial ${args[*]} --quiet --out DIR"
  echo "run $name: $cmd"
  /usr/bin/time -f "%e %U" -o "$tmp/time" nice -n "${NICE:-10}" "$bin" "${args[@]}" --quiet --out "$tmp" > "$tmp/stdout"
  read -r wall cpu < "$tmp/time"
  kind=wet; [ "$suc" = 0 ] && kind=dry
  printf 'command: %s\ncommit: %s (plus the working tree at the time)\ndate: %s\nwall_s: %s\ncpu_s: %s\n' \
    "$cmd" "$commit" "$(date -u +%FT%TZ)" "$wall" "$cpu" > "$tmp/cmd"
  mv "$tmp/triaxial_$kind.csv" "$out/$name.csv"
  mv "$tmp/cmd" "$out/$name.cmd"
  mv "$tmp/summary.txt" "$out/$name.txt"
  rm -rf "$tmp"
  echo "done $name: ${wall} s wall, ${cpu} s CPU"
done
