command: triaxial --n 4000 --confining 10 --mu-prep 0 --E 1e9 --seed 2 --suction 5000 --wet-only --friction-limit contact --packing PACKING --quiet --out DIR
commit: 9cd6971 (plus the working tree at the time)
date: 2026-12-18T04:06:02Z
wall_s: 408.97
cpu_s: 285.70
consolidated: no
