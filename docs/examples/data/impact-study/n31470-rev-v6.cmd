command: agglomerate_impact --n 31470 --size-distribution number --seed 1 --v0 6 --bonds reversible --out DIR
commit: 4457712 (plus the working tree at the time)
date: 2026-12-18T07:20:01Z
wall_s: 2261.00
cpu_s: 2220.12
