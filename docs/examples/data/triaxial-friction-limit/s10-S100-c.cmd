command: triaxial --n 4000 --confining 10 --suction 100 --wet-only --friction-limit contact --quiet --out DIR
commit: 0cd37f9 (plus the working tree at the time)
date: 2026-12-17T20:51:59Z
wall_s: 325.08
cpu_s: 215.29
