command: tensile_cohesion --mode shear --n-shear 2000 --size-ratio 10 --seed 1 --vratio 5e-4 --gravity 9.81 --sigma-n 200,400,800 --no-dry --law exact --grow-steps 300000 --out DIR
commit: c6a4b9f (plus the working tree at the time)
date: 2026-12-18T02:42:21Z
wall_s: 767.25
cpu_s: 465.18
