command: tensile_cohesion --mode shear --n-shear 2000 --size-ratio 2 --seed 1 --vratio 2.5e-3 --gravity 9.81 --sigma-n 200,400,800 --no-dry --out DIR
commit: 564877a (plus the working tree at the time)
date: 2026-12-17T23:11:22Z
wall_s: 182.45
cpu_s: 105.70
