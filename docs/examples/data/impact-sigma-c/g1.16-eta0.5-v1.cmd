command: agglomerate_impact --n 400 --seed 1 --gamma 1.16 --eta 0.5 --v0 1 --out DIR
commit: da334d4 (plus the working tree at the time)
date: 2026-12-18T06:33:31Z
wall_s: 41.75
cpu_s: 27.25
