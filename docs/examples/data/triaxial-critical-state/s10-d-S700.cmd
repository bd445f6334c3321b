command: triaxial --n 4000 --confining 10 --mu-prep 0 --E 1e8 --seed 2 --suction 700 --wet-only --friction-limit contact --packing PACKING --quiet --out DIR
commit: b460d5a (plus the working tree at the time)
date: 2026-12-17T23:52:55Z
wall_s: 484.75
cpu_s: 160.83
consolidated: no
