command: triaxial --n 4000 --confining 200 --mu-prep 0 --E 1e8 --seed 2 --suction 700 --wet-only --friction-limit contact --packing PACKING --quiet --out DIR
commit: 367071b (plus the working tree at the time)
date: 2026-12-17T23:47:02Z
wall_s: 327.96
cpu_s: 102.86
consolidated: no
