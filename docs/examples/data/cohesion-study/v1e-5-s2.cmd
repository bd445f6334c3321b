command: tensile_cohesion --mode shear --n-shear 2000 --size-ratio 2 --seed 2 --vratio 1e-5 --gravity 9.81 --sigma-n 200,400,800 --no-dry --out DIR
commit: cb781c5 (plus the working tree at the time)
date: 2026-12-17T23:51:33Z
wall_s: 104.03
cpu_s: 69.03
