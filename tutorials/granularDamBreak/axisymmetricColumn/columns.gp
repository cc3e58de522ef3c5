# The axisymmetric deposits (columnTable's columns.dat) against the laws (laws.dat,
# sampled by bin/depositLawCurves axisymmetric).
# Run in postProcessing/ by Allrun.
set terminal pngcairo size 1200,500 enhanced
set output 'columns.png'
set multiplot layout 1,2
set logscale xy
set grid
set xlabel 'a = h_0/R_0'
set key top left
set xrange [0.3:6]
set ylabel '(R_∞ - R_0)/R_0'
set title 'Runout radius'
plot 'columns.dat' using 1:3 with points pointtype 7 pointsize 1.5 title 'granularSPH (10 d front)', \
     'columns.dat' using 1:4 with points pointtype 6 pointsize 1.5 title 'granularSPH (farthest particle)', \
     'laws.dat' using 1:2 with lines linewidth 2 title 'Lube et al. 2004'
set ylabel 'H_∞/R_0'
set title 'Final height at the axis'
plot 'columns.dat' using 1:7 with points pointtype 7 pointsize 1.5 title 'granularSPH', \
     'laws.dat' using 1:3 with lines linewidth 2 title 'Lajeunesse et al. 2004'
unset multiplot
