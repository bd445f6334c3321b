command: agglomerate_impact --n 31470 --size-distribution number --seed 1 --v0 8 --bonds reversible --out DIR
commit: 9254135 (plus the working tree at the time)
date: 2026-12-18T06:14:01Z
wall_s: 3044.97
cpu_s: 2265.57
