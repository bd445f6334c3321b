command: triaxial --n 4000 --confining 50 --mu-prep 0 --E 2.5e9 --seed 2 --suction 700 --wet-only --friction-limit contact --packing PACKING --quiet --out DIR
commit: 9cd6971 (plus the working tree at the time)
date: 2026-12-18T04:22:14Z
wall_s: 280.52
cpu_s: 267.75
consolidated: no
