command: triaxial --n 4000 --confining 200 --mu-prep 0 --E 1e9 --seed 2 --suction 700 --wet-only --friction-limit contact --packing PACKING --quiet --out DIR
commit: 7d6da39 (plus the working tree at the time)
date: 2026-12-18T00:52:50Z
wall_s: 543.60
cpu_s: 144.29
consolidated: no
