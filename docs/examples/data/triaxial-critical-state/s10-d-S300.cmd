command: triaxial --n 4000 --confining 10 --mu-prep 0 --E 1e8 --seed 2 --suction 300 --wet-only --friction-limit contact --packing PACKING --quiet --out DIR
commit: b460d5a (plus the working tree at the time)
date: 2026-12-17T23:44:50Z
wall_s: 532.84
cpu_s: 171.07
consolidated: no
