# Bed level downstream of the inflow strip in the water L_sat run (grain volume per 5 d segment / (phi_b 5 d W), plus the lift of the base by the bed feeder, which feeds the bed from below where the flux takes grains away) at t = 0, at the end of the spin-up and at the end
# run in this folder: gnuplot lsat_bed_level.gp
set terminal pngcairo size 900,620 enhanced font 'DejaVu Sans,11'
set output 'lsat_bed_level.png'
set key box opaque
set grid
set xlabel 'x downstream of the inflow [d]'
set ylabel 'bed level [d]'
set key bottom right
plot 'lsat_bed_level_0.dat' u 1:2 w lp pt 7 ps 0.5 t 't = 0', '' u 1:3 w lp pt 7 ps 0.5 t 'end of spin-up', '' u 1:4 w lp pt 7 ps 0.5 t 'end'
set terminal svg size 900,620 enhanced font 'DejaVu Sans,11'
set output 'lsat_bed_level.svg'
replot
unset output
