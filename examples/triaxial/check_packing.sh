#!/usr/bin/env bash
# triaxial --packing end to end: a packing written by one run and read by the next gives
# the same summary to the bit; a run whose settings differ, or a damaged file, is refused
# with the file, line and field named, and the file is left as it was.
#   check_packing.sh TRIAXIAL_PROGRAM
set -eu
prog=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
run() { "$prog" --n 60 --dry --strain 0.002 --quiet --packing "$work/pk.txt" "$@"; }

run --out "$work/a" > /dev/null 2> "$work/err" || fail "first run: $(cat "$work/err")"
grep -q 'packing written' "$work/err" || fail "the first run did not write the packing"
run --out "$work/b" > /dev/null 2> "$work/err" || fail "second run: $(cat "$work/err")"
grep -q 'packing read' "$work/err" || fail "the second run did not read the packing"
cmp -s "$work/a/summary.txt" "$work/b/summary.txt" || fail "summaries differ: $(diff "$work/a/summary.txt" "$work/b/summary.txt")"
cmp -s "$work/a/triaxial_dry.csv" "$work/b/triaxial_dry.csv" || fail "shear rows differ"
echo "a packing read back gives the same summary and rows to the bit"

cp "$work/pk.txt" "$work/pk.orig"
if run --mu-prep 0.3 --out "$work/c" > /dev/null 2> "$work/err"; then fail "a packing of mu_prep 0.1 was used for mu_prep 0.3"; fi
grep -q "pk.txt:2: field mu_prep: the packing has 0.1, this run needs 0.3 " "$work/err" ||
  fail "the refusal does not name file, line and field: $(cat "$work/err")"
cmp -s "$work/pk.txt" "$work/pk.orig" || fail "a refused packing file was changed"
echo "refused: $(cat "$work/err")"

head -n 30 "$work/pk.orig" > "$work/pk.txt"
if run --out "$work/d" > /dev/null 2> "$work/err"; then fail "a truncated packing was read"; fi
grep -q "pk.txt:31: unexpected end of file" "$work/err" || fail "truncated file: $(cat "$work/err")"
cmp -s "$work/pk.txt" <(head -n 30 "$work/pk.orig") || fail "a damaged packing file was overwritten"
echo "refused: $(cat "$work/err")"
