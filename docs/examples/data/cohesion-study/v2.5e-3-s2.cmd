command: tensile_cohesion --mode shear --n-shear 2000 --size-ratio 2 --seed 2 --vratio 2.5e-3 --gravity 9.81 --sigma-n 200,400,800 --no-dry --out DIR
commit: 564877a (plus the working tree at the time)
date: 2026-12-17T23:38:44Z
wall_s: 171.90
cpu_s: 113.55
