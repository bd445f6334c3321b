command: tensile_cohesion --mode tension --n 2000 --size-ratio 2 --seed 2 --vratio 5e-4 --no-dry --out DIR
commit: 564877a (plus the working tree at the time)
date: 2026-12-17T23:33:35Z
wall_s: 23.54
cpu_s: 15.66
