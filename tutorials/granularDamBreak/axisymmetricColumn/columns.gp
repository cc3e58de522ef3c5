# The axisymmetric deposits (columnTable's columns.dat) against the laws (laws.dat,
# sampled by bin/depositLawCurves axisymmetric): 4 mm filled, 2 mm (Allrun -fine) open.
# Run in postProcessing/ by Allrun.
set terminal pngcairo size 1200,500 enhanced
set output 'columns.png'
set multiplot layout 1,2
set logscale xy
set grid
set xlabel 'a = h_0/R_0'
set key top left
set xrange [0.3:6]
at(s, col) = column(10) == s ? column(col) : 1/0
set ylabel '(R_∞ - R_0)/R_0'
set title 'Runout radius'
plot 'columns.dat' using 1:(at(0.004, 3)) with points pointtype 7 pointsize 1.5 lc 1 title '4 mm, 10 d front', \
     'columns.dat' using 1:(at(0.002, 3)) with points pointtype 6 pointsize 1.8 lc 1 title '2 mm, 10 d front', \
     'columns.dat' using 1:(at(0.004, 4)) with points pointtype 5 pointsize 1.5 lc 2 title '4 mm, farthest particle', \
     'columns.dat' using 1:(at(0.002, 4)) with points pointtype 4 pointsize 1.8 lc 2 title '2 mm, farthest particle', \
     'laws.dat' using 1:2 with lines linewidth 2 lc 'black' title 'Lube et al. 2004'
set key bottom right
set ylabel 'H_∞/R_0'
set title 'Final height at the axis'
plot 'columns.dat' using 1:(at(0.004, 7)) with points pointtype 7 pointsize 1.5 lc 1 title '4 mm', \
     'columns.dat' using 1:(at(0.002, 7)) with points pointtype 6 pointsize 1.8 lc 1 title '2 mm', \
     'laws.dat' using 1:3 with lines linewidth 2 lc 'black' title 'Lajeunesse et al. 2004'
unset multiplot
