command: agglomerate_impact --n 4000 --size-distribution number --seed 3 --out DIR
commit: 0747e39 (plus the working tree at the time)
date: 2026-12-18T00:35:18Z
wall_s: 310.35
cpu_s: 275.64
