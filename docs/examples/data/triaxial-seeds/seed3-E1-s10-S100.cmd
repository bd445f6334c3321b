command: triaxial --n 4000 --confining 10 --mu-prep 0 --E 1e9 --seed 3 --suction 100 --wet-only --friction-limit contact --packing PACKING --quiet --out DIR
commit: 9fc4de4 (plus the working tree at the time)
date: 2026-12-18T07:29:41Z
wall_s: 380.01
cpu_s: 319.14
consolidated: no
