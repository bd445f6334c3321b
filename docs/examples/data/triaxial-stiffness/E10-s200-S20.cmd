command: triaxial --n 4000 --confining 200 --mu-prep 0 --E 1e10 --seed 2 --suction 20 --wet-only --friction-limit contact --packing PACKING --quiet --out DIR
commit: 90a577f (plus the working tree at the time)
date: 2026-12-18T03:33:02Z
wall_s: 521.84
cpu_s: 373.62
consolidated: no
