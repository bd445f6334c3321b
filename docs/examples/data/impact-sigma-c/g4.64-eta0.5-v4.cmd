command: agglomerate_impact --n 400 --seed 1 --gamma 4.64 --eta 0.5 --v0 4 --out DIR
commit: ce17089 (plus the working tree at the time)
date: 2026-12-18T06:25:21Z
wall_s: 22.16
cpu_s: 14.68
