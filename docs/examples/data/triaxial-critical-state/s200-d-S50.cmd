command: triaxial --n 4000 --confining 200 --mu-prep 0 --E 1e8 --seed 2 --suction 50 --wet-only --friction-limit contact --packing PACKING --quiet --out DIR
commit: 367071b (plus the working tree at the time)
date: 2026-12-17T23:24:26Z
wall_s: 371.41
cpu_s: 118.60
consolidated: no
