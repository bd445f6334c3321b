command: triaxial --n 4000 --confining 10 --mu-prep 0.5 --E 1e8 --seed 2 --suction 700 --wet-only --friction-limit contact --packing PACKING --quiet --out DIR
commit: b460d5a (plus the working tree at the time)
date: 2026-12-18T00:37:04Z
wall_s: 565.74
cpu_s: 153.95
consolidated: no
