command: tensile_cohesion --mode shear --n-shear 2000 --size-ratio 1 --seed 5 --vratio 5e-4 --gravity 9.81 --sigma-n 200,400,800 --no-dry --out DIR
commit: cb781c5 (plus the working tree at the time)
date: 2026-12-18T00:04:00Z
wall_s: 124.92
cpu_s: 82.29
