command: tensile_cohesion --mode shear --n-shear 2000 --size-ratio 2 --seed 2 --vratio 5e-4 --gravity 9.81 --sigma-n 200,400,800 --out DIR
commit: 564877a (plus the working tree at the time)
date: 2026-12-17T23:15:38Z
wall_s: 255.87
cpu_s: 165.29
