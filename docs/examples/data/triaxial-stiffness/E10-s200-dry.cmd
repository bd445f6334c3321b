command: triaxial --n 4000 --confining 200 --mu-prep 0 --E 1e10 --seed 2 --dry --packing PACKING --quiet --out DIR
commit: cdb54fc (plus the working tree at the time)
date: 2026-12-18T01:12:21Z
wall_s: 1049.72
cpu_s: 271.58
consolidated: yes
