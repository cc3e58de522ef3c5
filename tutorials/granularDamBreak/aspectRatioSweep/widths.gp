# How the deposit answers the channel (sweepTable's widths.dat): for a = 1.2,
# 3.2 and 7, the runout and the final height against each law, from the
# experiments' 45 mm channel (filled square) through 90, 180 and 360 mm to
# plane strain (open circle), 4 mm solid and 2 mm (if run) dashed; the box is
# the 10 % target.
# Run in postProcessing/ by Allrun -widths.
set terminal pngcairo size 1200,560
set output 'widths.png'
set multiplot layout 1,2
set grid
set key top right font ',9'
set xrange [0.4:1.5]
set yrange [0.4:1.6]
set object 1 rect from 0.9,0.9 to 1.1,1.1 fs empty border lc 'black' dt 2
row(a, s) = strcol(1) ne '#' && column(3) == a && strcol(2) eq s
col(a, s, c) = row(a, s) ? 1 + column(c) : 1/0
pick(m, a, s, c) = (row(a, s) && strcol(1) eq m) ? 1 + column(c) : 1/0
do for [law in "Lube Lajeunesse"] {
    r = law eq 'Lube' ? 14 : 17
    set xlabel sprintf('runout (L_{∞} - l_0)/l_0 against %s et al. 2005', law)
    set ylabel sprintf('final height H_{∞}/l_0 against %s et al. 2005', law)
    plot for [i = 1:3] 'widths.dat' u (col(word("1.2 3.2 7", i) + 0, '0.004', r)):(col(word("1.2 3.2 7", i) + 0, '0.004', r + 1)) \
             w lp pt 7 ps 0.8 lw 2 lc i t 'a = '.word("1.2 3.2 7", i).', 4 mm', \
         for [i = 1:3] 'widths.dat' u (col(word("1.2 3.2 7", i) + 0, '0.002', r)):(col(word("1.2 3.2 7", i) + 0, '0.002', r + 1)) \
             w lp pt 6 ps 0.8 lw 2 dt 2 lc i t 'a = '.word("1.2 3.2 7", i).', 2 mm', \
         'widths.dat' u (pick('channel', column(3), strcol(2), r)):(pick('channel', column(3), strcol(2), r + 1)) \
             w p pt 5 ps 1.6 lc 'black' t 'W = 45 mm (the experiments)', \
         'widths.dat' u (pick('planeStrain', column(3), strcol(2), r)):(pick('planeStrain', column(3), strcol(2), r + 1)) \
             w p pt 6 ps 1.6 lc 'black' t 'plane strain'
}
unset multiplot
