command: triaxial --n 4000 --confining 200 --mu-prep 0 --E 1e9 --seed 2 --suction 50 --wet-only --friction-limit contact --packing PACKING --quiet --out DIR
commit: cdb54fc (plus the working tree at the time)
date: 2026-12-18T00:49:27Z
wall_s: 424.64
cpu_s: 165.01
consolidated: no
