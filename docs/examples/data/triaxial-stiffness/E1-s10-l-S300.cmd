command: triaxial --n 4000 --confining 10 --mu-prep 0.5 --E 1e9 --seed 2 --suction 300 --wet-only --friction-limit contact --packing PACKING --quiet --out DIR
commit: 9254135 (plus the working tree at the time)
date: 2026-12-18T06:08:47Z
wall_s: 366.10
cpu_s: 298.20
consolidated: no
