command: agglomerate_impact --n 2000 --size-distribution number --seed 1 --out DIR
commit: 9c3c263 (plus the working tree at the time)
date: 2026-12-17T23:05:50Z
wall_s: 176.31
cpu_s: 115.66
