command: tensile_cohesion --mode shear --n-shear 2000 --size-ratio 4 --seed 5 --vratio 5e-4 --gravity 9.81 --sigma-n 200,400,800 --no-dry --out DIR
commit: cb781c5 (plus the working tree at the time)
date: 2026-12-18T00:10:14Z
wall_s: 228.95
cpu_s: 152.69
