command: triaxial --n 4000 --confining 40 --suction 20 --wet-only --friction-limit contact_capillary_viscous --quiet --out DIR
commit: 0cd37f9 (plus the working tree at the time)
date: 2026-12-17T20:29:28Z
wall_s: 247.48
cpu_s: 167.33
