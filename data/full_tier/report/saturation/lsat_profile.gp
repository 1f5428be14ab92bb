# Direct measurement of L_sat: time-averaged flux q(x)/q_sat downstream of an inflow strip of zero flux, with the fits q_sat + (q_0 - q_sat) exp(-x/L_sat). Fluid: horizontally averaged 1D column.
# run in this folder: gnuplot lsat_profile.gp
set terminal pngcairo size 900,620 enhanced font 'DejaVu Sans,11'
set output 'lsat_profile.png'
set key box opaque
set grid
set xlabel 'x downstream of the inflow [d]'
set ylabel 'q(x) / q_{sat} (fitted, or far-field mean)'
set key bottom right
plot 'lsat_profile.dat' u ($5 == 0 ? $1 : 1/0):2:3 w yerr pt 7 ps 0.5 lc 1 t 'water (L_{sat} = 41.9 d)', '' u ($5 == 0 ? $1 : 1/0):4 w l lw 2 lc 1 notitle, \
  'lsat_profile.dat' u ($5 == 1 ? $1 : 1/0):2:3 w yerr pt 7 ps 0.5 lc 2 t 's = 20 (L_{sat} undetermined; q / far-field q)', \
  'lsat_profile.dat' u ($5 == 2 ? $1 : 1/0):2:3 w yerr pt 7 ps 0.5 lc 3 t 's = 50 (L_{sat} undetermined; q / far-field q)'
set terminal svg size 900,620 enhanced font 'DejaVu Sans,11'
set output 'lsat_profile.svg'
replot
unset output
