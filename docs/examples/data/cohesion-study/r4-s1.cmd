command: tensile_cohesion --mode shear --n-shear 2000 --size-ratio 4 --seed 1 --vratio 5e-4 --gravity 9.81 --sigma-n 200,400,800 --no-dry --out DIR
commit: 564877a (plus the working tree at the time)
date: 2026-12-17T23:05:30Z
wall_s: 219.68
cpu_s: 145.07
