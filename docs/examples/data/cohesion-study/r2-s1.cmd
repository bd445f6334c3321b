command: tensile_cohesion --mode shear --n-shear 2000 --size-ratio 2 --seed 1 --vratio 5e-4 --gravity 9.81 --sigma-n 200,400,800 --out DIR
commit: 564877a (plus the working tree at the time)
date: 2026-12-17T22:58:57Z
wall_s: 181.33
cpu_s: 157.24
