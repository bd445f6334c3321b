command: triaxial --n 4000 --confining 10 --mu-prep 0 --E 1e8 --seed 2 --dry --packing PACKING --quiet --out DIR
commit: 367071b (plus the working tree at the time)
date: 2026-12-17T22:58:46Z
wall_s: 324.47
cpu_s: 184.56
consolidated: yes
