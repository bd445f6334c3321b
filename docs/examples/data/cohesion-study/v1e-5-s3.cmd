command: tensile_cohesion --mode shear --n-shear 2000 --size-ratio 2 --seed 3 --vratio 1e-5 --gravity 9.81 --sigma-n 200,400,800 --no-dry --out DIR
commit: cb781c5 (plus the working tree at the time)
date: 2026-12-17T23:53:10Z
wall_s: 97.13
cpu_s: 63.86
