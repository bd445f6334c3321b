command: triaxial --n 4000 --confining 40 --suction 20 --wet-only --friction-limit contact --quiet --out DIR
commit: 0cd37f9 (plus the working tree at the time)
date: 2026-12-17T20:34:17Z
wall_s: 287.96
cpu_s: 185.06
