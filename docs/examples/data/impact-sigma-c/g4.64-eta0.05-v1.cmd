command: agglomerate_impact --n 400 --seed 1 --gamma 4.64 --eta 0.05 --v0 1 --out DIR
commit: ce17089 (plus the working tree at the time)
date: 2026-12-18T06:23:47Z
wall_s: 39.84
cpu_s: 25.72
