command: triaxial --n 4000 --confining 10 --suction 700 --wet-only --friction-limit contact --quiet --out DIR
commit: 0cd37f9 (plus the working tree at the time)
date: 2026-12-17T20:22:50Z
wall_s: 184.09
cpu_s: 173.75
