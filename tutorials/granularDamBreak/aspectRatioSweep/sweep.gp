# The deposits of the aspect-ratio sweep (sweepTable's sweep.dat) against
# the channel laws (laws.dat, sampled by bin/depositLawCurves plane), log-log:
# runout (L - l0)/l0 and final height H/l0; the exponents of Balmforth &
# Kerswell (no prefactors) drawn through Lube's law at a = 3.2.
# Run in postProcessing/ by Allrun.
set terminal pngcairo size 1200,520
set output 'sweep.png'
set multiplot layout 1,2
set logscale xy
set xlabel 'a = h_0/l_0'
set grid
set key bottom right font ',9' spacing 0.9
sel(m, s, col) = (strcol(1) eq m && strcol(2) eq s) ? column(col) : 1/0
set xrange [0.4:15]
set ylabel '(L_{∞} - l_0)/l_0'
plot 'sweep.dat' u 3:(sel('channel', '0.004', 4)) w lp pt 7 lw 2 t 'channel, 4 mm', \
     'sweep.dat' u 3:(sel('channel', '0.002', 4)) w lp pt 6 lw 2 t 'channel, 2 mm', \
     'sweep.dat' u 3:(sel('planeStrain', '0.004', 4)) w lp pt 5 lw 2 t 'plane strain, 4 mm', \
     'sweep.dat' u 3:(sel('planeStrain', '0.002', 4)) w lp pt 4 lw 2 t 'plane strain, 2 mm', \
     'laws.dat' u 1:2 w l dt 2 lw 2 lc 'black' t 'Lube et al. 2005', \
     'laws.dat' u 1:4 w l dt 3 lw 2 lc 'black' t 'Lajeunesse et al. 2005', \
     'laws.dat' u 1:6 w l dt 4 lc 'gray' t 'slope 0.9 (wide channels), Balmforth and Kerswell 2005', \
     'laws.dat' u 1:7 w l dt 5 lc 'gray' t 'slope 0.65 (narrow slots), Balmforth and Kerswell 2005'
set ylabel 'H_{∞}/l_0'
plot 'sweep.dat' u 3:(sel('channel', '0.004', 6)) w lp pt 7 lw 2 t 'channel, 4 mm', \
     'sweep.dat' u 3:(sel('channel', '0.002', 6)) w lp pt 6 lw 2 t 'channel, 2 mm', \
     'sweep.dat' u 3:(sel('planeStrain', '0.004', 6)) w lp pt 5 lw 2 t 'plane strain, 4 mm', \
     'sweep.dat' u 3:(sel('planeStrain', '0.002', 6)) w lp pt 4 lw 2 t 'plane strain, 2 mm', \
     'laws.dat' u 1:3 w l dt 2 lw 2 lc 'black' t 'Lube et al. 2005', \
     'laws.dat' u 1:5 w l dt 3 lw 2 lc 'black' t 'Lajeunesse et al. 2005'
unset multiplot
