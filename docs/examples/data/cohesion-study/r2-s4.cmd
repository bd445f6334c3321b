command: tensile_cohesion --mode shear --n-shear 2000 --size-ratio 2 --seed 4 --vratio 5e-4 --gravity 9.81 --sigma-n 200,400,800 --no-dry --out DIR
commit: cb781c5 (plus the working tree at the time)
date: 2026-12-17T23:57:54Z
wall_s: 176.77
cpu_s: 96.01
