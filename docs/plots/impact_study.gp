# The [AgglomerateImpact] size and size-distribution study (scripts/repro/impact_study.sh)
# against the paper's Eqs. 15-17 at each run's own I_c (the -ic run and runs at other v0 left out): run with
#   scripts/repro/impact_study_table.py --csv docs/examples/data/impact-study/table.csv
#   gnuplot docs/plots/impact_study.gp
if (!exists("f")) f = 'docs/examples/data/impact-study/table.csv'
if (!exists("out")) out = 'docs/examples/impact_study.png'
set terminal pngcairo size 1500,480 font ',11'
set output out
set datafile separator ','
set datafile columnheaders
set multiplot layout 1,3 title 'Agglomerate impact at v0 = 4 m/s against N (circles: uniform by number, triangles: by volume; filled: reversible, open: irreversible)'
set xlabel 'spheres N'
set logscale x
set xrange [700:45000]
set key bottom right
sel(b, d, c) = (strcol('bonds') eq b && strcol('dist') eq d && column('ic') == 0 && column('v0') == 4) ? column(c) : 1/0
rv = '#1b7837'; ir = '#d73027'
set ylabel '({/Symbol s}_p / {/Symbol s}_c) / Eq. 15'
set yrange [0.4:2.1]
plot 1 lc rgb 'gray' dt 2 notitle, \
     f using 'N':(sel('reversible', 'number', 's_rel')) with points pt 7 ps 1.3 lc rgb rv title 'reversible', \
     f using 'N':(sel('irreversible', 'number', 's_rel')) with points pt 6 ps 1.3 lc rgb ir title 'irreversible', \
     f using 'N':(sel('reversible', 'volume', 's_rel')) with points pt 9 ps 1.3 lc rgb rv notitle, \
     f using 'N':(sel('irreversible', 'volume', 's_rel')) with points pt 8 ps 1.3 lc rgb ir notitle
unset key
set ylabel 'D_{stop} / D_0 - Eq. 16'
set yrange [-0.4:0.3]
plot 0 lc rgb 'gray' dt 2 notitle, \
     f using 'N':(sel('reversible', 'number', 'D_diff')) with points pt 7 ps 1.3 lc rgb rv title 'reversible', \
     f using 'N':(sel('irreversible', 'number', 'D_diff')) with points pt 6 ps 1.3 lc rgb ir title 'irreversible', \
     f using 'N':(sel('reversible', 'volume', 'D_diff')) with points pt 9 ps 1.3 lc rgb rv notitle, \
     f using 'N':(sel('irreversible', 'volume', 'D_diff')) with points pt 8 ps 1.3 lc rgb ir notitle
set ylabel '((Delta E/E)/(v_i/v_p)) / Eq. 17'
set yrange [0:10]
plot 1 lc rgb 'gray' dt 2 notitle, \
     f using 'N':(sel('reversible', 'number', 'E_rel')) with points pt 7 ps 1.3 lc rgb rv title 'reversible', \
     f using 'N':(sel('irreversible', 'number', 'E_rel')) with points pt 6 ps 1.3 lc rgb ir title 'irreversible', \
     f using 'N':(sel('reversible', 'volume', 'E_rel')) with points pt 9 ps 1.3 lc rgb rv notitle, \
     f using 'N':(sel('irreversible', 'volume', 'E_rel')) with points pt 8 ps 1.3 lc rgb ir notitle
unset multiplot
