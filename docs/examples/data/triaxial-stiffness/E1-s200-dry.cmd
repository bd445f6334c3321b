command: triaxial --n 4000 --confining 200 --mu-prep 0 --E 1e9 --seed 2 --dry --packing PACKING --quiet --out DIR
commit: 64a7ba1 (plus the working tree at the time)
date: 2026-12-17T23:55:38Z
wall_s: 512.62
cpu_s: 165.60
consolidated: yes
