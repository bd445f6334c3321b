command: agglomerate_impact --n 2000 --size-distribution number --seed 2 --out DIR
commit: 21c489b (plus the working tree at the time)
date: 2026-12-17T23:20:37Z
wall_s: 164.93
cpu_s: 108.08
