# figExt(b, c): ratio n_inf/n_0 and exchange time T_ex (with fit errors) against sqrt(Theta), water; open symbols: fits not averaged (decay not seen within the window); paper: T_ex ~ 70 sqrt(d/g)
# run in this folder: gnuplot figExt_water_Tex.gp
set terminal pngcairo size 900,620 enhanced font 'DejaVu Sans,11'
set output 'figExt_water_Tex.png'
set key box opaque
set grid
set xlabel '{/Symbol Q}^{1/2}'
set ylabel 'T_{ex}/(d/g)^{1/2}'
set y2label 'n_{/Symbol \245}/n_0'
set y2tics
set ytics nomirror
set yrange [0:*]
set y2range [0:1.2]
set key top right
plot 'sweep.dat' u 2:($17 > 0 && $24 > 0 ? $17 : 1/0):18 w yerrorbars pt 7 ps 1.2 lc rgb 'black' t 'T_{ex}', \
  'sweep.dat' u 2:($17 > 0 && $24 == 0 ? $17 : 1/0):18 w yerrorbars pt 6 ps 1.2 lc rgb 'gray40' t 'T_{ex}, not averaged (T_{ex} > window or n_{/Symbol \245} < 0)', \
  70 w l dt 2 lc rgb 'gray' t 'paper: 70', 'sweep.dat' u 2:($19 > 0 ? $19 : 1/0) axes x1y2 w lp pt 6 ps 1.2 lc rgb 'red' t 'n_{/Symbol \245}/n_0'
set terminal svg size 900,620 enhanced font 'DejaVu Sans,11'
set output 'figExt_water_Tex.svg'
replot
unset output
