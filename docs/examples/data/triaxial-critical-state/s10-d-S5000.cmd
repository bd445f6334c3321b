command: triaxial --n 4000 --confining 10 --mu-prep 0 --E 1e8 --seed 2 --suction 5000 --wet-only --friction-limit contact --packing PACKING --quiet --out DIR
commit: b460d5a (plus the working tree at the time)
date: 2026-12-18T00:01:30Z
wall_s: 513.87
cpu_s: 157.00
consolidated: no
