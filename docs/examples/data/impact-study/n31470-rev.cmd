command: agglomerate_impact --n 31470 --size-distribution number --seed 1 --bonds reversible --out DIR
commit: c7a5e47 (plus the working tree at the time)
date: 2026-12-18T03:20:41Z
wall_s: 4249.48
cpu_s: 2827.55
