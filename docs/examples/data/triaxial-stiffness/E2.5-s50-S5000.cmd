command: triaxial --n 4000 --confining 50 --mu-prep 0 --E 2.5e9 --seed 2 --suction 5000 --wet-only --friction-limit contact --packing PACKING --quiet --out DIR
commit: 9254135 (plus the working tree at the time)
date: 2026-12-18T07:16:57Z
wall_s: 215.62
cpu_s: 214.28
consolidated: no
