command: agglomerate_impact --n 4000 --size-distribution number --seed 1 --v0 4.896 --out DIR
commit: 0747e39 (plus the working tree at the time)
date: 2026-12-18T00:12:43Z
wall_s: 410.49
cpu_s: 265.32
