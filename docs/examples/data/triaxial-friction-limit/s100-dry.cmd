command: triaxial --n 4000 --confining 100 --dry --quiet --out DIR
commit: ebe201d (plus the working tree at the time)
date: 2026-12-17T21:09:20Z
wall_s: 174.51
cpu_s: 112.88
