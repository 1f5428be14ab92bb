# figUU: mean grain velocity u-bar/sqrt((s-1) g d) against sqrt(Theta/Theta_d); air with upsaltation (constant, fitted)
# run in this folder: gnuplot figUU_air.gp
set terminal pngcairo size 900,620 enhanced font 'DejaVu Sans,11'
set output 'figUU_air.png'
set key box opaque
set grid
set xlabel '({/Symbol Q}/{/Symbol Q}_d)^{1/2}'
set ylabel 'u^p/((s-1)gd)^{1/2}'
set key top left
set xrange [1:*]
set yrange [0:*]
plot 'sweep.dat' u 3:12:20 w yerrorbars pt 7 ps 1.2 lc rgb 'black' t 'air (s = 2000)', \
  'model.dat' u 6:($7 > 0 ? $7 : 1/0) w l lw 2 lc rgb 'red' t 'upsaltation, fitted'
set terminal svg size 900,620 enhanced font 'DejaVu Sans,11'
set output 'figUU_air.svg'
replot
unset output
