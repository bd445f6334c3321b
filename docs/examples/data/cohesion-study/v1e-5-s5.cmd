command: tensile_cohesion --mode shear --n-shear 2000 --size-ratio 2 --seed 5 --vratio 1e-5 --gravity 9.81 --sigma-n 200,400,800 --no-dry --out DIR
commit: 68446ee (plus the working tree at the time)
date: 2026-12-18T00:24:58Z
wall_s: 102.01
cpu_s: 68.08
