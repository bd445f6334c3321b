command: triaxial --sweep --quiet --out DIR
commit: 3f56411
date: 2026-12-17T21:06:25Z
wall_s: 171.88
cpu_s: 116.83
