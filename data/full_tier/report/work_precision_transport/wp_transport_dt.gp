# dt = t_c/N for a steady flux (water, L = 200 d, T = 200 sqrt(d/g), 4 seeds per N): each run's deviation from the fitted q_inf (points) and the 2-sigma bound of the fitted dt bias a/N (line) against CPU time; dashed: 2 %
# run in this folder: gnuplot wp_transport_dt.gp
set terminal pngcairo size 900,620 enhanced font 'DejaVu Sans,11'
set output 'wp_transport_dt.png'
set key box opaque
set grid
set logscale xy
set xlabel 'CPU time of one run [s]'
set ylabel 'relative deviation of q_{sat}'
set key left bottom
plot 'wp_transport_dt.dat' u 3:($8 > 0 ? $8 : 1/0) w p pt 7 t '|q - q_{inf}|/q_{inf}, one run', '' u 3:($2 == 1 ? $7 : 1/0):(sprintf('N = %d', $1)) w labels offset 0,1 notitle, '' u 3:7 w lp pt 6 t 'bound of the dt bias (2 sigma)', 0.02 w l dt 2 lc rgb 'black' t '2 %'
set terminal svg size 900,620 enhanced font 'DejaVu Sans,11'
set output 'wp_transport_dt.svg'
replot
unset output
