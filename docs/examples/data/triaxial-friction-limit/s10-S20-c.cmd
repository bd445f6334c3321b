command: triaxial --n 4000 --confining 10 --suction 20 --wet-only --friction-limit contact --quiet --out DIR
commit: 0cd37f9 (plus the working tree at the time)
date: 2026-12-17T20:16:46Z
wall_s: 285.43
cpu_s: 248.33
