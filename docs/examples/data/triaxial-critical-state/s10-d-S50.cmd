command: triaxial --n 4000 --confining 10 --mu-prep 0 --E 1e8 --seed 2 --suction 50 --wet-only --friction-limit contact --packing PACKING --quiet --out DIR
commit: 367071b (plus the working tree at the time)
date: 2026-12-17T23:16:26Z
wall_s: 689.44
cpu_s: 206.27
consolidated: no
