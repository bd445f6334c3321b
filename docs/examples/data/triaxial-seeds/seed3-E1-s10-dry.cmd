command: triaxial --n 4000 --confining 10 --mu-prep 0 --E 1e9 --seed 3 --dry --packing PACKING --quiet --out DIR
commit: 9fc4de4 (plus the working tree at the time)
date: 2026-12-18T07:23:21Z
wall_s: 375.18
cpu_s: 277.62
consolidated: yes
