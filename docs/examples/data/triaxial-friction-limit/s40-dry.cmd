command: triaxial --n 4000 --confining 40 --dry --quiet --out DIR
commit: 0cd37f9 (plus the working tree at the time)
date: 2026-12-17T20:25:21Z
wall_s: 150.63
cpu_s: 141.75
