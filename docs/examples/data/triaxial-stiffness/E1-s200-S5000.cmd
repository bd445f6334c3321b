command: triaxial --n 4000 --confining 200 --mu-prep 0 --E 1e9 --seed 2 --suction 5000 --wet-only --friction-limit contact --packing PACKING --quiet --out DIR
commit: 7d6da39 (plus the working tree at the time)
date: 2026-12-18T00:55:30Z
wall_s: 160.18
cpu_s: 130.34
consolidated: no
