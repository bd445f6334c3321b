command: agglomerate_impact --n 2000 --size-distribution volume --seed 2 --out DIR
commit: 21c489b (plus the working tree at the time)
date: 2026-12-17T23:24:03Z
wall_s: 205.20
cpu_s: 138.51
