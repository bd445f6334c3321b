command: tensile_cohesion --mode shear --n-shear 2000 --size-ratio 4 --seed 2 --vratio 5e-4 --gravity 9.81 --sigma-n 200,400,800 --no-dry --law exact --out DIR
commit: c6a4b9f (plus the working tree at the time)
date: 2026-12-18T03:21:28Z
wall_s: 243.55
cpu_s: 176.23
