command: triaxial --n 4000 --confining 200 --mu-prep 0 --E 1e10 --seed 2 --suction 300 --wet-only --friction-limit contact --packing PACKING --quiet --out DIR
commit: 90a577f (plus the working tree at the time)
date: 2026-12-18T04:00:36Z
wall_s: 371.52
cpu_s: 275.58
consolidated: no
