command: triaxial --n 4000 --confining 200 --mu-prep 0 --E 1e10 --seed 2 --suction 5000 --wet-only --friction-limit contact --packing PACKING --quiet --out DIR
commit: 90a577f (plus the working tree at the time)
date: 2026-12-18T04:08:01Z
wall_s: 445.21
cpu_s: 274.79
consolidated: no
