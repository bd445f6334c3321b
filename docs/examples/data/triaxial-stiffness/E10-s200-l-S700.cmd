command: triaxial --n 4000 --confining 200 --mu-prep 0.5 --E 1e10 --seed 2 --suction 700 --wet-only --friction-limit contact --packing PACKING --quiet --out DIR
commit: 9254135 (plus the working tree at the time)
date: 2026-12-18T06:51:27Z
wall_s: 228.29
cpu_s: 224.84
consolidated: no
