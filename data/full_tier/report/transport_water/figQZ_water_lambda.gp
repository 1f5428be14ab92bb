# figQZ(a) inset: transport-layer thickness lambda against sqrt(Theta/Theta_d), water; paper: from ~d/2 to ~d
# run in this folder: gnuplot figQZ_water_lambda.gp
set terminal pngcairo size 900,620 enhanced font 'DejaVu Sans,11'
set output 'figQZ_water_lambda.png'
set key box opaque
set grid
set xlabel '({/Symbol Q}/{/Symbol Q}_d)^{1/2}'
set ylabel '{/Symbol l}/d'
set yrange [0:1.5]
set key top left
plot 'sweep.dat' u 3:13:14 w yerrorbars pt 7 ps 1.2 lc rgb 'black' t 'sedrans', 0.5 w l dt 2 lc rgb 'gray' t 'd/2', 1 w l dt 2 lc rgb 'gray40' t 'd'
set terminal svg size 900,620 enhanced font 'DejaVu Sans,11'
set output 'figQZ_water_lambda.svg'
replot
unset output
