command: tensile_cohesion --mode shear --n-shear 2000 --size-ratio 2 --seed 2 --vratio 5e-4 --gravity 0 --sigma-n 200,400,800 --no-dry --out DIR
commit: 564877a (plus the working tree at the time)
date: 2026-12-17T23:45:57Z
wall_s: 139.74
cpu_s: 92.80
