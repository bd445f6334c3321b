command: triaxial --n 4000 --confining 50 --mu-prep 0 --E 2.5e9 --seed 2 --dry --packing PACKING --quiet --out DIR
commit: 9cd6971 (plus the working tree at the time)
date: 2026-12-18T04:11:59Z
wall_s: 356.78
cpu_s: 288.61
consolidated: yes
