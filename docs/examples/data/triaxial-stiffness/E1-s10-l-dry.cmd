command: triaxial --n 4000 --confining 10 --mu-prep 0.5 --E 1e9 --seed 2 --dry --packing PACKING --quiet --out DIR
commit: 9254135 (plus the working tree at the time)
date: 2026-12-18T05:30:11Z
wall_s: 415.53
cpu_s: 313.16
consolidated: yes
