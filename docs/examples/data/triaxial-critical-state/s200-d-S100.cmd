command: triaxial --n 4000 --confining 200 --mu-prep 0 --E 1e8 --seed 2 --suction 100 --wet-only --friction-limit contact --packing PACKING --quiet --out DIR
commit: b460d5a (plus the working tree at the time)
date: 2026-12-17T23:30:36Z
wall_s: 372.55
cpu_s: 114.04
consolidated: no
