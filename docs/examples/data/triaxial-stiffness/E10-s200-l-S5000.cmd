command: triaxial --n 4000 --confining 200 --mu-prep 0.5 --E 1e10 --seed 2 --suction 5000 --wet-only --friction-limit contact --packing PACKING --quiet --out DIR
commit: 9254135 (plus the working tree at the time)
date: 2026-12-18T06:55:02Z
wall_s: 215.15
cpu_s: 213.59
consolidated: no
