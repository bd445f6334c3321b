# Critical states of the triaxial critical-state study (scripts/repro/triaxial_study.sh
# critical-state and stiffness): the table's means (the dense packing at the --stiff-at
# pressures and E, dense and loose elsewhere); run in the data folder:
#   cd docs/examples/data/triaxial-critical-state && gnuplot ../../../plots/triaxial_critical_state.gp
# Reads critical_states.csv (scripts/repro/triaxial_critical_state_table.py --csv);
# writes triaxial-critical-state.png: (a) q against p_cont and (b) q_cont against p_cont
# ([CriticalStateDEM] Figs. 6c, 6d), (c) q against Bishop's p' = p + S_r S (Fig. 6b),
# (d) e against p_cont (Fig. 10), each suction one colour, the dry runs black;
# (a)-(c) on log-log axes, so the 10 kPa points are not crowded at the origin.
set datafile separator ","
set terminal pngcairo size 1200,1000 font "sans,11" noenhanced
set output "../../triaxial-critical-state.png"
set multiplot layout 2,2
set grid
set key bottom right font ",9"
S = "20 50 100 200 300 700 5000"
dry(c) = ($1 == 0 ? column(c) : 1/0)
wet(c, s) = ($1 == s ? column(c) : 1/0)
Ms = 0.73
set logscale xy
set xlabel "p_cont (kPa)"
set ylabel "q (kPa)"
set title "(a) q against p_cont (Fig. 6c)"
plot "critical_states.csv" using (dry(6)):(dry(5)) skip 1 with points pt 7 ps 1.5 lc rgb "black" title "dry", \
     for [i=1:7] "critical_states.csv" using (wet(6, word(S, i) + 0)):(wet(5, word(S, i) + 0)) skip 1 with points pt 5 lc i title "S = ".word(S, i)." kPa", \
     Ms * x with lines dt 2 lc rgb "black" title "q = 0.73 p_cont"
set ylabel "q_cont (kPa)"
set title "(b) q_cont against p_cont (Fig. 6d)"
plot "critical_states.csv" using (dry(6)):(dry(7)) skip 1 with points pt 7 ps 1.5 lc rgb "black" title "dry", \
     for [i=1:7] "critical_states.csv" using (wet(6, word(S, i) + 0)):(wet(7, word(S, i) + 0)) skip 1 with points pt 5 lc i title "S = ".word(S, i)." kPa", \
     Ms * x with lines dt 2 lc rgb "black" title "q_cont = 0.73 p_cont"
set xlabel "p' = p + S_r S (kPa)"
set ylabel "q (kPa)"
set title "(c) q against Bishop's p' (Fig. 6b)"
plot "critical_states.csv" using (dry(15)):(dry(5)) skip 1 with points pt 7 ps 1.5 lc rgb "black" title "dry", \
     for [i=1:7] "critical_states.csv" using (wet(15, word(S, i) + 0)):(wet(5, word(S, i) + 0)) skip 1 with points pt 5 lc i title "S = ".word(S, i)." kPa", \
     Ms * x with lines dt 2 lc rgb "black" title "q = 0.73 p'"
unset logscale
set logscale x
set xlabel "p_cont (kPa)"
set ylabel "critical e"
set key top right
set title "(d) e against p_cont (Fig. 10)"
plot "critical_states.csv" using (dry(6)):(dry(10)) skip 1 with linespoints pt 7 ps 1.5 lc rgb "black" title "dry", \
     for [i=1:7] "critical_states.csv" using (wet(6, word(S, i) + 0)):(wet(10, word(S, i) + 0)) skip 1 with linespoints pt 5 lc i title "S = ".word(S, i)." kPa", \
     0.755 - 9.89e-5 * x / 101 with lines dt 2 lc rgb "black" title "Eq. 6, Table 2 (dry)"
unset multiplot
