command: triaxial --n 4000 --confining 200 --mu-prep 0 --E 1e10 --seed 2 --suction 50 --wet-only --friction-limit contact --packing PACKING --quiet --out DIR
commit: 90a577f (plus the working tree at the time)
date: 2026-12-18T03:47:24Z
wall_s: 475.04
cpu_s: 341.65
consolidated: no
