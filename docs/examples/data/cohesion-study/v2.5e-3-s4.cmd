command: tensile_cohesion --mode shear --n-shear 2000 --size-ratio 2 --seed 4 --vratio 2.5e-3 --gravity 9.81 --sigma-n 200,400,800 --no-dry --out DIR
commit: cb781c5 (plus the working tree at the time)
date: 2026-12-18T00:14:46Z
wall_s: 158.51
cpu_s: 105.79
