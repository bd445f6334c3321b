command: triaxial  --quiet --out DIR
commit: 3f56411
date: 2026-12-17T21:03:33Z
wall_s: 246.24
cpu_s: 165.33
