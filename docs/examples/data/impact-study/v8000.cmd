command: agglomerate_impact --n 8000 --size-distribution volume --seed 1 --out DIR
commit: 21c489b (plus the working tree at the time)
date: 2026-12-18T00:05:47Z
wall_s: 1289.43
cpu_s: 830.77
