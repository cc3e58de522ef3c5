# The deposits of the aspect-ratio sweep (sweepTable's sweep.dat) against
# the channel laws, log-log: runout (L - l0)/l0 and final height H/l0; the
# exponents of Balmforth & Kerswell (no prefactors) drawn through Lube's
# law at a = 3.2.
# Run in postProcessing/ by Allrun.
set terminal pngcairo size 1200,520
set output 'sweep.png'
set multiplot layout 1,2
set logscale xy
set xlabel 'a = h_0/l_0'
set grid
set key bottom right font ',9' spacing 0.9
lube_r(a) = a <= 1.8 ? 1.2*a : (a >= 2.8 ? 1.9*a**(2./3) : 2.16 + (1.9*2.8**(2./3) - 2.16)*(a - 1.8))
lube_h(a) = a <= 1.15 ? a : a**0.4
laj_r(a) = a < 3 ? 1.8*a : 2.3*a**(2./3)
laj_h(a) = a < 0.7 ? a : 0.7**(2./3)*a**(1./3)
sel(m, s, col) = (strcol(1) eq m && strcol(2) eq s) ? column(col) : 1/0
set xrange [0.4:15]
set ylabel '(L_{∞} - l_0)/l_0'
plot 'sweep.dat' u 3:(sel('channel', '0.004', 4)) w lp pt 7 lw 2 t 'channel, 4 mm', \
     'sweep.dat' u 3:(sel('channel', '0.002', 4)) w lp pt 6 lw 2 t 'channel, 2 mm', \
     'sweep.dat' u 3:(sel('planeStrain', '0.004', 4)) w lp pt 5 lw 2 t 'plane strain, 4 mm', \
     'sweep.dat' u 3:(sel('planeStrain', '0.002', 4)) w lp pt 4 lw 2 t 'plane strain, 2 mm', \
     lube_r(x) w l dt 2 lw 2 lc 'black' t 'Lube et al. 2005', \
     laj_r(x) w l dt 3 lw 2 lc 'black' t 'Lajeunesse et al. 2005', \
     1.45*x**0.9 w l dt 4 lc 'gray' t 'slope 0.9 (wide channels), Balmforth and Kerswell 2005', \
     1.98*x**0.65 w l dt 5 lc 'gray' t 'slope 0.65 (narrow slots), Balmforth and Kerswell 2005'
set ylabel 'H_{∞}/l_0'
plot 'sweep.dat' u 3:(sel('channel', '0.004', 6)) w lp pt 7 lw 2 t 'channel, 4 mm', \
     'sweep.dat' u 3:(sel('channel', '0.002', 6)) w lp pt 6 lw 2 t 'channel, 2 mm', \
     'sweep.dat' u 3:(sel('planeStrain', '0.004', 6)) w lp pt 5 lw 2 t 'plane strain, 4 mm', \
     'sweep.dat' u 3:(sel('planeStrain', '0.002', 6)) w lp pt 4 lw 2 t 'plane strain, 2 mm', \
     lube_h(x) w l dt 2 lw 2 lc 'black' t 'Lube et al. 2005', \
     laj_h(x) w l dt 3 lw 2 lc 'black' t 'Lajeunesse et al. 2005'
unset multiplot
