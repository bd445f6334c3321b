command: triaxial --n 4000 --confining 10 --mu-prep 0 --E 1e9 --seed 4 --suction 100 --wet-only --friction-limit contact --packing PACKING --quiet --out DIR
commit: 9fc4de4 (plus the working tree at the time)
date: 2026-12-18T07:39:48Z
wall_s: 302.39
cpu_s: 300.29
consolidated: no
