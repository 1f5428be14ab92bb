# Saturated flux q_sat against Theta for each s of the sweep: the runs behind the threshold fits (Theta = 1.5, 2, 3 x the first guess of Theta_d)
# run in this folder: gnuplot density_flux.gp
set terminal pngcairo size 900,620 enhanced font 'DejaVu Sans,11'
set output 'density_flux.png'
set key box opaque
set grid
set logscale x
set xlabel '{/Symbol Q}'
set ylabel 'q_{sat} [d (gd)^{1/2}]'
set logscale y
set format y '%g'
set key top left
plot for [s in '2 5 10 20 50 100 200 500 1000 2000 '] 'density_runs.dat' u ($1 == s+0 ? $2 : 1/0):3:4 w yerr pt 7 t 's = '.s
set terminal svg size 900,620 enhanced font 'DejaVu Sans,11'
set output 'density_flux.svg'
replot
unset output
