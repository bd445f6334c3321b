command: agglomerate_impact --n 4000 --size-distribution volume --seed 2 --out DIR
commit: 0747e39 (plus the working tree at the time)
date: 2026-12-18T00:41:22Z
wall_s: 362.78
cpu_s: 350.18
