# figUZ(a) inset: flow speed at z = 1 d against sqrt(Theta/Theta_d), water; line: least-squares fit u = c u* (c = 3.83)
# run in this folder: gnuplot figUZ_water_inset.gp
set terminal pngcairo size 900,620 enhanced font 'DejaVu Sans,11'
set output 'figUZ_water_inset.png'
set key box opaque
set grid
set xlabel '({/Symbol Q}/{/Symbol Q}_d)^{1/2}'
set ylabel 'u(z = 1d)/(gd)^{1/2}'
set key top left
plot 'sweep.dat' u 3:15 w p pt 7 ps 1.2 lc rgb 'black' t 'sedrans', 'model.dat' u 5:13 w l dt 2 lw 2 lc rgb 'red' t 'u = c u_*'
set terminal svg size 900,620 enhanced font 'DejaVu Sans,11'
set output 'figUZ_water_inset.svg'
replot
unset output
