command: triaxial --n 4000 --confining 10 --mu-prep 0.5 --E 1e9 --seed 2 --suction 5000 --wet-only --friction-limit contact --packing PACKING --quiet --out DIR
commit: 9254135 (plus the working tree at the time)
date: 2026-12-18T06:17:57Z
wall_s: 226.20
cpu_s: 225.07
consolidated: no
