command: triaxial --n 4000 --confining 10 --mu-prep 0 --E 1e8 --seed 2 --suction 20 --wet-only --friction-limit contact --packing PACKING --quiet --out DIR
commit: 367071b (plus the working tree at the time)
date: 2026-12-17T23:04:56Z
wall_s: 369.83
cpu_s: 217.55
consolidated: no
