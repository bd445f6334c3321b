command: agglomerate_impact --n 2000 --size-distribution volume --seed 3 --out DIR
commit: 0747e39 (plus the working tree at the time)
date: 2026-12-18T00:24:22Z
wall_s: 189.70
cpu_s: 123.37
