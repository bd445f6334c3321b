command: triaxial --n 4000 --confining 10 --mu-prep 0 --E 1e8 --seed 2 --suction 200 --wet-only --friction-limit contact --packing PACKING --quiet --out DIR
commit: b460d5a (plus the working tree at the time)
date: 2026-12-17T23:35:57Z
wall_s: 538.35
cpu_s: 175.66
consolidated: no
