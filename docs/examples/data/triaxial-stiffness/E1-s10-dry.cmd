command: triaxial --n 4000 --confining 10 --mu-prep 0 --E 1e9 --seed 2 --dry --packing PACKING --quiet --out DIR
commit: 7d6da39 (plus the working tree at the time)
date: 2026-12-18T00:22:35Z
wall_s: 1067.18
cpu_s: 360.72
consolidated: yes
