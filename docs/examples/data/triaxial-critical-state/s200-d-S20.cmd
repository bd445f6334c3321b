command: triaxial --n 4000 --confining 200 --mu-prep 0 --E 1e8 --seed 2 --suction 20 --wet-only --friction-limit contact --packing PACKING --quiet --out DIR
commit: 11726ad (plus the working tree at the time)
date: 2026-12-17T23:18:07Z
wall_s: 376.87
cpu_s: 122.88
consolidated: no
