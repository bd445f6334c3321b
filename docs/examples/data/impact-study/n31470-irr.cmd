command: agglomerate_impact --n 31470 --size-distribution number --seed 1 --bonds irreversible --out DIR
commit: c7a5e47 (plus the working tree at the time)
date: 2026-12-18T03:15:27Z
wall_s: 3936.17
cpu_s: 2515.89
