# Relaxation of the flux q, the number of moving grains n and their mean velocity u_bar after the steps of Theta (s = 2), each normalised by its own exponential fit, log scale: u_bar relaxes on T_u = 3.19, n on T_n = 13.7 sqrt(d/g); model tsat_bedload 1.63
# run in this folder: gnuplot tsat_components.gp
set terminal pngcairo size 900,620 enhanced font 'DejaVu Sans,11'
set output 'tsat_components.png'
set key box opaque
set grid
set logscale y
set yrange [0.02:1.5]
set xlabel 't - t_{step} [(d/g)^{1/2}]'
set ylabel '(x - x_{inf})/(x_0 - x_{inf})'
plot 'tsat_components.dat' u 1:2 w l lw 2 lc rgb 'black' t 'q up', '' u 1:3 w l lw 2 lc rgb 'red' t 'n up', '' u 1:4 w l lw 2 lc rgb 'blue' t 'mean u_p up', '' u 1:5 w l dt 2 lc rgb 'black' t 'q down', '' u 1:6 w l dt 2 lc rgb 'red' t 'n down', '' u 1:7 w l dt 2 lc rgb 'blue' t 'mean u_p down', exp(-x/1.63) w l lc rgb 'gray50' t 'exp(-t/T_{sat,model})'
set terminal svg size 900,620 enhanced font 'DejaVu Sans,11'
set output 'tsat_components.svg'
replot
unset output
