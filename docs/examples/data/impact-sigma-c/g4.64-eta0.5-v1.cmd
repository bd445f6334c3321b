command: agglomerate_impact --n 400 --seed 1 --gamma 4.64 --eta 0.5 --v0 1 --out DIR
commit: ce17089 (plus the working tree at the time)
date: 2026-12-18T06:24:59Z
wall_s: 48.35
cpu_s: 30.65
