# u+(z+) with the differential mixing length eq:l (R_c = 7) and van Driest eq:l2 (R_vD = 26); viscous sublayer u+ = z+ and log law u+ = ln(z+)/kappa + B (B from van Driest); Lee & Moser DNS points
# run in this folder: gnuplot figUwall.gp
set terminal pngcairo size 900,620 enhanced font 'DejaVu Sans,11'
set output 'figUwall.png'
set key box opaque
set grid
set logscale x
set xrange [0.1:1e5]
set yrange [0:32]
set xlabel 'z^+ = z u_*/{/Symbol n}'
set ylabel 'u^+ = u/u_*'
set key top left
plot 'van_driest.dat' u 1:2 w l lw 2 lc rgb 'black' t 'van Driest, R_{vD} = 26', \
  'differential.dat' u 1:2 w l lw 2 dt 2 lc rgb 'red' t 'differential eq:l, R_c = 7', \
  (x < 15 ? x : 1/0) w l dt 3 lc rgb 'blue' t 'u^+ = z^+', \
  (x > 5 ? log(x)/0.4 + 5.21531854228293 : 1/0) w l dt 4 lc rgb 'dark-green' t 'ln(z^+)/{/Symbol k} + B', \
  'dns_544.dat' u 1:2 every 3 w p pt 6 ps 0.6 lc rgb 'gray40' t 'DNS Re_{/Symbol t} = 544', \
  'dns_5186.dat' u 1:2 every 8 w p pt 4 ps 0.6 lc rgb 'orange' t 'DNS Re_{/Symbol t} = 5186'
set terminal svg size 900,620 enhanced font 'DejaVu Sans,11'
set output 'figUwall.svg'
replot
unset output
