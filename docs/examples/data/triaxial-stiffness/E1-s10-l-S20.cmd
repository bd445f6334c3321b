command: triaxial --n 4000 --confining 10 --mu-prep 0.5 --E 1e9 --seed 2 --suction 20 --wet-only --friction-limit contact --packing PACKING --quiet --out DIR
commit: 9254135 (plus the working tree at the time)
date: 2026-12-18T05:40:20Z
wall_s: 608.60
cpu_s: 402.47
consolidated: no
