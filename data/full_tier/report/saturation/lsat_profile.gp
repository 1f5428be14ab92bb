# Direct measurement of L_sat: time-averaged flux q(x)/q_sat downstream of an inflow strip of zero flux, with the fits q_sat + (q_0 - q_sat) exp(-x/L_sat) (saltation: from x_50 on, x measured from there). Fluid: one 1D column per x segment (local equilibrium).
# run in this folder: gnuplot lsat_profile.gp
set terminal pngcairo size 900,620 enhanced font 'DejaVu Sans,11'
set output 'lsat_profile.png'
set key box opaque
set grid
set xlabel 'x downstream of the inflow [d]'
set ylabel 'q(x) / q_{sat} (fitted, or far-field mean)'
set key bottom right
plot 'lsat_profile.dat' u ($5 == 0 ? $1 : 1/0):2:3 w yerr pt 7 ps 0.5 lc 1 t 'water (L_{sat} = 16.5 d)', '' u ($5 == 0 && $1 >= 0 ? $1 : 1/0):4 w l lw 2 lc 1 notitle, \
  'lsat_profile.dat' u ($5 == 1 ? $1 : 1/0):2:3 w yerr pt 7 ps 0.5 lc 2 t 's = 20 (L_{sat} = 100 d)', '' u ($5 == 1 && $1 >= 77.5 ? $1 : 1/0):4 w l lw 2 lc 2 notitle, \
  'lsat_profile.dat' u ($5 == 2 ? $1 : 1/0):2:3 w yerr pt 7 ps 0.5 lc 3 t 's = 50 (L_{sat} = 153 d)', '' u ($5 == 2 && $1 >= 381.25 ? $1 : 1/0):4 w l lw 2 lc 3 notitle
set terminal svg size 900,620 enhanced font 'DejaVu Sans,11'
set output 'lsat_profile.svg'
replot
unset output
