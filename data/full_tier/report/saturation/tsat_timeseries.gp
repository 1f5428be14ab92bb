# Flux time series of the T_sat run: spin-up at Theta_1, then steps Theta_1 <-> Theta_2
# run in this folder: gnuplot tsat_timeseries.gp
set terminal pngcairo size 900,620 enhanced font 'DejaVu Sans,11'
set output 'tsat_timeseries.png'
set key box opaque
set grid
set xlabel 't [(d/g)^{1/2}]'
set ylabel 'q [d (gd)^{1/2}]'
set y2label '{/Symbol Q}'
set y2tics
set ytics nomirror
plot 'tsat_timeseries.dat' u 1:2 w l lc rgb 'black' t 'q(t)', '' u 1:3 axes x1y2 w l lc rgb 'red' t '{/Symbol Q}(t)'
set terminal svg size 900,620 enhanced font 'DejaVu Sans,11'
set output 'tsat_timeseries.svg'
replot
unset output
