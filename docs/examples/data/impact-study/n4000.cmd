command: agglomerate_impact --n 4000 --size-distribution number --seed 1 --out DIR
commit: 9c3c263 (plus the working tree at the time)
date: 2026-12-17T23:14:26Z
wall_s: 515.08
cpu_s: 297.10
