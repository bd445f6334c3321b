command: agglomerate_impact --n 1000 --size-distribution number --seed 1 --out DIR
commit: 9c3c263 (plus the working tree at the time)
date: 2026-12-17T23:02:53Z
wall_s: 75.91
cpu_s: 45.99
