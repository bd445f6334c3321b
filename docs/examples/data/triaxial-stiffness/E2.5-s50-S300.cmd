command: triaxial --n 4000 --confining 50 --mu-prep 0 --E 2.5e9 --seed 2 --suction 300 --wet-only --friction-limit contact --packing PACKING --quiet --out DIR
commit: 9254135 (plus the working tree at the time)
date: 2026-12-18T07:13:21Z
wall_s: 234.86
cpu_s: 233.38
consolidated: no
