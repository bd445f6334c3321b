command: triaxial --n 4000 --confining 100 --suction 700 --wet-only --friction-limit contact_capillary_viscous --quiet --out DIR
commit: ebe201d (plus the working tree at the time)
date: 2026-12-17T21:25:25Z
wall_s: 661.75
cpu_s: 130.16
