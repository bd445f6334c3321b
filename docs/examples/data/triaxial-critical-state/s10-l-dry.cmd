command: triaxial --n 4000 --confining 10 --mu-prep 0.5 --E 1e8 --seed 2 --dry --packing PACKING --quiet --out DIR
commit: b460d5a (plus the working tree at the time)
date: 2026-12-18T00:10:18Z
wall_s: 527.97
cpu_s: 170.83
consolidated: yes
