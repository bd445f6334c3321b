command: agglomerate_impact --n 8000 --size-distribution number --seed 1 --out DIR
commit: 21c489b (plus the working tree at the time)
date: 2026-12-17T23:44:18Z
wall_s: 1214.44
cpu_s: 790.05
