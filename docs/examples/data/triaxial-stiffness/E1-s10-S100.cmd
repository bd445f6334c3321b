command: triaxial --n 4000 --confining 10 --mu-prep 0 --E 1e9 --seed 2 --suction 100 --wet-only --friction-limit contact --packing PACKING --quiet --out DIR
commit: 7d6da39 (plus the working tree at the time)
date: 2026-12-18T00:40:54Z
wall_s: 1099.13
cpu_s: 392.40
consolidated: no
