command: triaxial --n 4000 --confining 200 --mu-prep 0 --E 1e10 --seed 2 --suction 200 --wet-only --friction-limit contact --packing PACKING --quiet --out DIR
commit: 90a577f (plus the working tree at the time)
date: 2026-12-18T03:54:24Z
wall_s: 420.44
cpu_s: 303.42
consolidated: no
