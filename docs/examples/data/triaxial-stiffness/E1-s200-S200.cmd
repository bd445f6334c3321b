command: triaxial --n 4000 --confining 200 --mu-prep 0 --E 1e9 --seed 2 --suction 200 --wet-only --friction-limit contact --packing PACKING --quiet --out DIR
commit: cdb54fc (plus the working tree at the time)
date: 2026-12-18T00:54:51Z
wall_s: 324.33
cpu_s: 146.96
consolidated: no
