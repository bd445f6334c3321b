command: agglomerate_impact --n 31470 --size-distribution number --seed 1 --v0 6 --bonds irreversible --out DIR
commit: dd98a91 (plus the working tree at the time)
date: 2026-12-18T07:51:02Z
wall_s: 1855.90
cpu_s: 1687.56
