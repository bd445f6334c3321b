command: agglomerate_impact --n 4000 --size-distribution volume --seed 1 --out DIR
commit: 0747e39 (plus the working tree at the time)
date: 2026-12-18T00:30:08Z
wall_s: 345.63
cpu_s: 298.72
