command: triaxial --n 4000 --confining 200 --mu-prep 0.5 --E 1e9 --seed 2 --dry --packing PACKING --quiet --out DIR
commit: 8934844 (plus the working tree at the time)
date: 2026-12-18T01:12:49Z
wall_s: 955.83
cpu_s: 155.13
consolidated: yes
