command: tensile_cohesion --mode shear --n-shear 2000 --size-ratio 10 --seed 2 --vratio 5e-4 --gravity 9.81 --sigma-n 200,400,800 --no-dry --law exact --grow-steps 300000 --out DIR
commit: c6a4b9f (plus the working tree at the time)
date: 2026-12-18T02:52:22Z
wall_s: 593.72
cpu_s: 430.61
