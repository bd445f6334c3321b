command: triaxial --n 4000 --confining 50 --mu-prep 0 --E 2.5e9 --seed 2 --suction 100 --wet-only --friction-limit contact --packing PACKING --quiet --out DIR
commit: 9cd6971 (plus the working tree at the time)
date: 2026-12-18T04:17:34Z
wall_s: 335.08
cpu_s: 315.82
consolidated: no
