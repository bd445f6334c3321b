command: agglomerate_impact --n 4000 --size-distribution number --seed 2 --out DIR
commit: 0747e39 (plus the working tree at the time)
date: 2026-12-18T00:19:22Z
wall_s: 398.13
cpu_s: 264.32
