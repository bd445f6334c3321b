command: agglomerate_impact --n 400 --seed 1 --gamma 1.16 --eta 0.05 --v0 4 --out DIR
commit: da334d4 (plus the working tree at the time)
date: 2026-12-18T06:32:50Z
wall_s: 18.56
cpu_s: 12.10
