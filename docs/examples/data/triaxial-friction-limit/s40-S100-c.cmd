command: triaxial --n 4000 --confining 40 --suction 100 --wet-only --friction-limit contact --quiet --out DIR
commit: 0cd37f9 (plus the working tree at the time)
date: 2026-12-17T20:59:25Z
wall_s: 207.66
cpu_s: 177.35
