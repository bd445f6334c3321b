# The Coulomb cohesion study ([CoulombCohesion], scripts/repro/cohesion_study.sh), run in
# the study's folder after
#   /usr/bin/python3 scripts/repro/cohesion_table.py . --dat cohesion_study
# left: c / c_th of the peak yield line against the size ratio d_max/d_min, with the
# polydispersity factor s (Eq. 7) and with s = 1 (mean and sample sd over the seeds),
# the band [8/15, 15/8] the paper's wording allows; right: c of the peak yield line and
# c_th = mu sigma_th (Eq. 8) against the wet coordination z, size ratio 2, bridge
# volumes 1e-4 to 2.5e-3 (<d>/2)^3, one point per seed.
set terminal pngcairo size 1000,420 font ",10"
set output "cohesion-study.png"
set multiplot layout 1,2
set grid
set xlabel "size ratio d_{max}/d_{min}"
set ylabel "c / c_{th} (peak yield line)"
set xrange [0.5:4.5]
set yrange [0:2]
set key top right font ",8"
plot 8.0/15 with lines lc rgb "gray60" dt 2 title "band of the paper's wording [8/15, 15/8]", \
     15.0/8 with lines lc rgb "gray60" dt 2 notitle, \
     1 with lines lc rgb "black" notitle, \
     "cohesion_study_ratio.dat" using ($1 - 0.06):3:4 with yerrorbars pt 7 ps 1.3 lc rgb "blue" title "with s (Eq. 7)", \
     "cohesion_study_ratio.dat" using ($1 + 0.06):5:6 with yerrorbars pt 5 ps 1.3 lc rgb "red" title "s = 1"
set xlabel "wet coordination z (bonds per sphere)"
set ylabel "cohesion [Pa]"
set autoscale x
set xrange [*:*]
set yrange [0:*]
set key bottom right font ",8"
plot "cohesion_study_water.dat" using 3:5 with points pt 7 ps 1.3 lc rgb "blue" title "c, peak yield line (DEM)", \
     "cohesion_study_water.dat" using 3:6 with points pt 6 ps 1.3 lc rgb "black" title "c_{th} = mu sigma_{th} (Eq. 8, with s)"
unset multiplot
