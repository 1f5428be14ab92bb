# figUZ(b) inset: flow speed at z = 1 d against sqrt(Theta/Theta_d), air
# run in this folder: gnuplot figUZ_air_inset.gp
set terminal pngcairo size 900,620 enhanced font 'DejaVu Sans,11'
set output 'figUZ_air_inset.png'
set key box opaque
set grid
set xlabel '({/Symbol Q}/{/Symbol Q}_d)^{1/2}'
set ylabel 'u(z = 1d)/(gd)^{1/2}'
set yrange [0:*]
set key top left
plot 'sweep.dat' u 3:15 w lp pt 7 ps 1.2 lc rgb 'black' t 'sedrans'
set terminal svg size 900,620 enhanced font 'DejaVu Sans,11'
set output 'figUZ_air_inset.svg'
replot
unset output
