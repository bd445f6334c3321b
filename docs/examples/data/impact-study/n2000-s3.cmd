command: agglomerate_impact --n 2000 --size-distribution number --seed 3 --out DIR
commit: 0747e39 (plus the working tree at the time)
date: 2026-12-18T00:21:12Z
wall_s: 109.77
cpu_s: 98.93
