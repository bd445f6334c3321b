command: tensile_cohesion --mode shear --n-shear 2000 --size-ratio 10 --seed 4 --vratio 5e-4 --gravity 9.81 --sigma-n 200,400,800 --no-dry --law exact --grow-steps 300000 --out DIR
commit: 6f37671 (plus the working tree at the time)
date: 2026-12-18T03:44:27Z
wall_s: 1012.04
cpu_s: 549.91
