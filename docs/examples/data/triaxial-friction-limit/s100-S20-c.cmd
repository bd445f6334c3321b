command: triaxial --n 4000 --confining 100 --suction 20 --wet-only --friction-limit contact --quiet --out DIR
commit: ebe201d (plus the working tree at the time)
date: 2026-12-17T21:14:23Z
wall_s: 157.19
cpu_s: 141.92
