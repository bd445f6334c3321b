command: triaxial --n 4000 --confining 100 --suction 20 --wet-only --friction-limit contact_capillary_viscous --quiet --out DIR
commit: ebe201d (plus the working tree at the time)
date: 2026-12-17T21:11:46Z
wall_s: 145.38
cpu_s: 132.21
