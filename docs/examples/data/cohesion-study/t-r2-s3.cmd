command: tensile_cohesion --mode tension --n 2000 --size-ratio 2 --seed 3 --vratio 5e-4 --no-dry --out DIR
commit: 564877a (plus the working tree at the time)
date: 2026-12-17T23:33:59Z
wall_s: 23.90
cpu_s: 15.67
