command: triaxial --n 4000 --confining 200 --mu-prep 0 --E 1e9 --seed 2 --suction 100 --wet-only --friction-limit contact --packing PACKING --quiet --out DIR
commit: 64a7ba1 (plus the working tree at the time)
date: 2026-12-18T00:04:42Z
wall_s: 543.99
cpu_s: 166.73
consolidated: no
