command: triaxial --n 4000 --confining 40 --suction 700 --wet-only --friction-limit contact --quiet --out DIR
commit: 0cd37f9 (plus the working tree at the time)
date: 2026-12-17T20:41:39Z
wall_s: 220.51
cpu_s: 157.81
