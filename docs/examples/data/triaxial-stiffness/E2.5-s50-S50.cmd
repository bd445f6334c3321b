command: triaxial --n 4000 --confining 50 --mu-prep 0 --E 2.5e9 --seed 2 --suction 50 --wet-only --friction-limit contact --packing PACKING --quiet --out DIR
commit: 9254135 (plus the working tree at the time)
date: 2026-12-18T07:05:22Z
wall_s: 280.68
cpu_s: 278.53
consolidated: no
