command: triaxial --n 4000 --confining 10 --suction 100 --wet-only --friction-limit contact_capillary_viscous --quiet --out DIR
commit: 0cd37f9 (plus the working tree at the time)
date: 2026-12-17T20:46:34Z
wall_s: 294.99
cpu_s: 194.72
