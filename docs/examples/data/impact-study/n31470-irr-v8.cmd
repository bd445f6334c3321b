command: agglomerate_impact --n 31470 --size-distribution number --seed 1 --v0 8 --bonds irreversible --out DIR
commit: 9254135 (plus the working tree at the time)
date: 2026-12-18T06:42:04Z
wall_s: 1683.50
cpu_s: 1552.28
