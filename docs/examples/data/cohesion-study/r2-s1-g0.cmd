command: tensile_cohesion --mode shear --n-shear 2000 --size-ratio 2 --seed 1 --vratio 5e-4 --gravity 0 --sigma-n 200,400,800 --no-dry --out DIR
commit: 564877a (plus the working tree at the time)
date: 2026-12-17T23:00:18Z
wall_s: 81.06
cpu_s: 72.66
