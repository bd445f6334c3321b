command: triaxial --n 4000 --confining 40 --suction 700 --wet-only --friction-limit contact_capillary_viscous --quiet --out DIR
commit: 0cd37f9 (plus the working tree at the time)
date: 2026-12-17T20:37:58Z
wall_s: 221.20
cpu_s: 154.96
