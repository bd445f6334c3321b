command: triaxial --n 4000 --confining 10 --dry --quiet --out DIR
commit: 0cd37f9 (plus the working tree at the time)
date: 2026-12-17T20:07:33Z
wall_s: 178.98
cpu_s: 177.52
