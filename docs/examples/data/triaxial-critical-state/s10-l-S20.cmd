command: triaxial --n 4000 --confining 10 --mu-prep 0.5 --E 1e8 --seed 2 --suction 20 --wet-only --friction-limit contact --packing PACKING --quiet --out DIR
commit: b460d5a (plus the working tree at the time)
date: 2026-12-18T00:20:15Z
wall_s: 597.06
cpu_s: 197.18
consolidated: no
