#!/usr/bin/env bash
# Resumable triaxial studies of [CriticalStateDEM] (docs/reproduction.md).
#
#   scripts/repro/triaxial_study.sh STUDY [BIN [OUT]]
#
# STUDY:
#   friction-limit  each wet shear with the library's default friction limit and with the
#                   contact-only limit, and the dry shear, at sigma_3 = 10, 40, 100 kPa
#                   (one packing per sigma_3, mu_prep 0.1)
#   critical-state  the contact-only limit at the seven suctions of Table 2 and dry, a dense
#                   (mu_prep 0) and a loose (mu_prep 0.5) packing, E = 0.1 GPa, sigma_3 =
#                   10 and 200 kPa (at 200 kPa 0.1 GPa is too soft, see stiffness: those
#                   runs are the evidence; other pressures need p/E <= 2e-5, a study of
#                   their own with E in the names, so no result of another E is skipped
#                   as done)
#   stiffness       E = 1 GPa, dense, sigma_3 = 200 and 10 kPa, dry and S = 100 kPa (E = 0.1
#                   GPa is in critical-state); the other six suctions at 200 kPa and
#                   E = 1 GPa; E = 10 GPa dry at 200 kPa; the loose packing (mu_prep
#                   0.5) dry and at S = 100 kPa at 200 kPa and E = 1 GPa; then at
#                   p/E <= 2e-5, where the critical state no longer moves with E: the
#                   seven suctions at 200 kPa and E = 10 GPa, the other six at 10 kPa and
#                   E = 1 GPa, and sigma_3 = 50 kPa at E = 2.5 GPa (dry, S = 100, 700 kPa);
#                   the loose packing (mu_prep 0.5) dry and at the seven suctions at 10 kPa
#                   (E = 1 GPa) and 200 kPa (E = 10 GPa); the other five suctions at 50 kPa
#   seeds           seeds 3 and 4 of the dense 10 kPa packing at E = 1 GPa (p/E = 1e-5), dry
#                   and S = 100 kPa: with the stiffness study's seed 2, the scatter between
#                   packings (scripts/repro/triaxial_seeds_table.py)
# BIN: the triaxial program (default build/dev/examples/triaxial); OUT: result folder
# (default docs/examples/data/triaxial-STUDY). Each configuration writes OUT/<name>.txt
# (the program's summary), OUT/<name>.csv (the shear rows) and OUT/<name>.cmd (command,
# commit, wall and CPU seconds), each moved into place only when the run has finished;
# a configuration whose .txt exists is skipped, so a study resumes where it stopped.
# Runs that share a packing read it from PACKINGS (default
# ~/.cache/pendular/triaxial-packings; triaxial --packing), so it is consolidated once.
# Environment: N (spheres, default 4000), NICE (default 10), NO_START_AFTER (HH:MM UTC;
# no configuration starts after its next occurrence), ONLY (an extended regex: only matching names run,
# e.g. two instances with ONLY='-d-' and ONLY='-l-' use both cores).
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
study=${1:?usage: triaxial_study.sh friction-limit|critical-state|stiffness|seeds [BIN [OUT]]}
bin=${2:-$here/build/dev/examples/triaxial}
out=${3:-$here/docs/examples/data/triaxial-$study}
n=${N:-4000}
packings=${PACKINGS:-${XDG_CACHE_HOME:-$HOME/.cache}/pendular/triaxial-packings}
mkdir -p "$out" "$packings"
commit=$(git -C "$here" rev-parse --short HEAD 2>/dev/null || echo unknown)
. "$here/scripts/repro/study_common.sh"
deadline=$(study_deadline)

# one line per configuration: name confining_kPa suction_kPa limit mu_prep E_Pa seed
# (suction 0 = dry; the limit is then irrelevant and written -)
configs() {
  case "$study" in
    friction-limit)
      for s3 in 10 40 100; do
        echo "s$s3-dry $s3 0 - 0.1 1e8 2"
        for S in 20 700 100; do
          [ "$s3" = 100 ] && [ "$S" = 100 ] && continue
          echo "s$s3-S$S-cc $s3 $S contact_capillary_viscous 0.1 1e8 2"
          echo "s$s3-S$S-c $s3 $S contact 0.1 1e8 2"
        done
      done ;;
    critical-state)
      for s3 in 10 200; do
        for prep in d l; do
          mu=0; [ "$prep" = l ] && mu=0.5
          echo "s$s3-$prep-dry $s3 0 - $mu 1e8 2"
          for S in 20 50 100 200 300 700 5000; do echo "s$s3-$prep-S$S $s3 $S contact $mu 1e8 2"; done
        done
      done ;;
    stiffness)
      for s3 in 200 10; do
        echo "E1-s$s3-dry $s3 0 - 0 1e9 2"
        echo "E1-s$s3-S100 $s3 100 contact 0 1e9 2"
      done
      for S in 20 50 200 300 700 5000; do echo "E1-s200-S$S 200 $S contact 0 1e9 2"; done
      echo "E10-s200-dry 200 0 - 0 1e10 2"
      echo "E1-s200-l-dry 200 0 - 0.5 1e9 2"
      echo "E1-s200-l-S100 200 100 contact 0.5 1e9 2"
      for S in 100 20 700 50 200 300 5000; do echo "E10-s200-S$S 200 $S contact 0 1e10 2"; done
      for S in 20 700 50 200 300 5000; do echo "E1-s10-S$S 10 $S contact 0 1e9 2"; done
      echo "E2.5-s50-dry 50 0 - 0 2.5e9 2"
      for S in 100 700; do echo "E2.5-s50-S$S 50 $S contact 0 2.5e9 2"; done
      for s3E in 10:1e9:E1 200:1e10:E10; do
        IFS=: read -r s3 E tag <<< "$s3E"
        echo "$tag-s$s3-l-dry $s3 0 - 0.5 $E 2"
        for S in 20 50 100 200 300 700 5000; do echo "$tag-s$s3-l-S$S $s3 $S contact 0.5 $E 2"; done
      done
      for S in 20 50 200 300 5000; do echo "E2.5-s50-S$S 50 $S contact 0 2.5e9 2"; done ;;
    seeds)
      for seed in 3 4; do
        echo "seed$seed-E1-s10-dry 10 0 - 0 1e9 $seed"
        echo "seed$seed-E1-s10-S100 10 100 contact 0 1e9 $seed"
      done ;;
    *) echo "triaxial_study.sh: unknown study '$study' (friction-limit, critical-state, stiffness, seeds)" >&2; exit 64 ;;
  esac
}

configs | while read -r name conf suc lim mu E seed; do
  study_skip "$name" "$deadline" && continue
  [ -f "$out/$name.txt" ] && { echo "skip $name (done)"; continue; }
  tmp="$out/.tmp-$name"
  rm -rf "$tmp"; mkdir -p "$tmp"
  args=(--n "$n" --confining "$conf" --mu-prep "$mu" --E "$E" --seed "$seed")
  if [ "$suc" = 0 ]; then args+=(--dry)
  else args+=(--suction "$suc" --wet-only --friction-limit "$lim"); fi
  pk="$packings/n$n-s$conf-mu$mu-E$E-seed$seed.txt"
  cmd="triaxial ${args[*]} --packing PACKING --quiet --out DIR"
  echo "run $name: $cmd"
  /usr/bin/time -f "%e %U" -o "$tmp/time" nice -n "${NICE:-10}" "$bin" "${args[@]}" --packing "$pk" --quiet --out "$tmp" \
    > "$tmp/stdout" 2> "$tmp/stderr"
  read -r wall cpu < "$tmp/time"
  kind=wet; [ "$suc" = 0 ] && kind=dry
  consolidated=no; grep -q 'packing written' "$tmp/stderr" && consolidated=yes
  printf 'command: %s\ncommit: %s (plus the working tree at the time)\ndate: %s\nwall_s: %s\ncpu_s: %s\nconsolidated: %s\n' \
    "$cmd" "$commit" "$(date -u +%FT%TZ)" "$wall" "$cpu" "$consolidated" > "$tmp/cmd"
  mv "$tmp/triaxial_$kind.csv" "$out/$name.csv"
  mv "$tmp/cmd" "$out/$name.cmd"
  mv "$tmp/summary.txt" "$out/$name.txt"
  rm -rf "$tmp"
  echo "done $name: ${wall} s wall, ${cpu} s CPU (consolidated: $consolidated)"
done
