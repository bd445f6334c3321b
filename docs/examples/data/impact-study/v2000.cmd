command: agglomerate_impact --n 2000 --size-distribution volume --seed 1 --out DIR
commit: 21c489b (plus the working tree at the time)
date: 2026-12-17T23:17:52Z
wall_s: 200.52
cpu_s: 128.88
