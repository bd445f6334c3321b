command: triaxial --n 4000 --confining 200 --mu-prep 0.5 --E 1e10 --seed 2 --dry --packing PACKING --quiet --out DIR
commit: 9254135 (plus the working tree at the time)
date: 2026-12-18T06:21:38Z
wall_s: 221.40
cpu_s: 219.85
consolidated: yes
