command: triaxial --n 4000 --confining 200 --mu-prep 0 --E 1e8 --seed 2 --dry --packing PACKING --quiet --out DIR
commit: 11726ad (plus the working tree at the time)
date: 2026-12-17T23:11:50Z
wall_s: 511.96
cpu_s: 146.88
consolidated: yes
