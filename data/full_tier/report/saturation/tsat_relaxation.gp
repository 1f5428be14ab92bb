# Direct measurement of T_sat: flux q(t) after a step of the Shields number (s = 2, Theta 0.2 <-> 0.4), phase-averaged over the cycles, with exponential fits; T_sat up = 10.7 +- 0.114, down = 8.67 +- 0.0583 sqrt(d/g); model tsat_bedload: 1.63 (paper parameters), 1.75 (parameters measured here)
# run in this folder: gnuplot tsat_relaxation.gp
set terminal pngcairo size 900,620 enhanced font 'DejaVu Sans,11'
set output 'tsat_relaxation.png'
set key box opaque
set grid
set xlabel 't - t_{step} [(d/g)^{1/2}]'
set ylabel 'q [d (gd)^{1/2}]'
set key right center
plot 'tsat_relaxation.dat' u 1:2 w p pt 7 ps 0.4 lc rgb 'red' t 'step up', \
  '' u 1:3 w l lw 2 lc rgb 'dark-red' t 'fit up', \
  '' u 1:4 w p pt 7 ps 0.4 lc rgb 'blue' t 'step down', \
  '' u 1:5 w l lw 2 lc rgb 'navy' t 'fit down'
set terminal svg size 900,620 enhanced font 'DejaVu Sans,11'
set output 'tsat_relaxation.svg'
replot
unset output
