# Seed Fig. 9: concentration profiles across the channel, one curve per adhesion energy, the
# band one standard error wide. Variables from rbc-plot: table, runs, energies, label.
set title sprintf('Concentration across the channel (%s)', label) noenhanced
set xlabel 'y / W'
set ylabel 'fraction of the row inside cells'
set key top center font ',8'
set grid lw 0.3
set xrange [0:1]
plot for [i = 1:runs] table index (i - 1) using 1:($2 - $3):($2 + $3) with filledcurves fs transparent solid 0.25 noborder lc i notitle, \
     for [i = 1:runs] table index (i - 1) using 1:2 with lines lw 2 lc i title sprintf('ε̄ = %s', word(energies, i))
