# Einstein number q* against the Shields number: Meyer-Peter & Mueller (1948) flume runs, the paper's bed-load model qsatbedload with its DEM water parameters (s = 2.68), and the MPM formula 8(Theta - 0.047)^{3/2}
# run in this folder: gnuplot bedload_flume.gp
set terminal pngcairo size 900,620 enhanced font 'DejaVu Sans,11'
set output 'bedload_flume.png'
set key box opaque
set grid
set logscale xy
set xlabel 'Shields number {/Symbol Q}'
set ylabel 'q^* = q/((s-1)gd^3)^{1/2}'
set key top left
set xrange [0.02:0.5]
set xtics (0.02, 0.05, 0.1, 0.2, 0.5)
set yrange [1e-4:3]
plot 'mpm_data.dat' u 1:2 w p pt 7 ps 0.7 lc rgb 'gray30' t 'Meyer-Peter and Mueller 1948', \
  'model.dat' u 1:($2 > 0 ? $2 : 1/0) w l lw 2 lc rgb 'red' t 'qsatbedload (paper parameters)', \
  'model.dat' u 1:($3 > 0 ? $3 : 1/0) w l lw 2 dt 2 lc rgb 'blue' t '8({/Symbol Q}-0.047)^{3/2}'
set terminal svg size 900,620 enhanced font 'DejaVu Sans,11'
set output 'bedload_flume.svg'
replot
unset output
