command: triaxial --n 4000 --confining 10 --mu-prep 0 --E 1e9 --seed 2 --suction 700 --wet-only --friction-limit contact --packing PACKING --quiet --out DIR
commit: 9cd6971 (plus the working tree at the time)
date: 2026-12-18T03:34:47Z
wall_s: 429.39
cpu_s: 310.54
consolidated: no
