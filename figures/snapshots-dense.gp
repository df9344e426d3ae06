# Dense suspension: membranes coloured by cell, one row per adhesion energy (ascending, top
# to bottom), three times per row (left to right), the channel 0 <= y/W <= 1 and 0 <= x/W < L/W.
# Variables from rbc-plot: table, runs, times, energies (space-separated eps_bar per row),
# strains (space-separated, row after row), aspect (L/W), label; terminal and output are set
# by rbc-plot.
set multiplot layout runs,times title sprintf('Dense suspension (%s)', label) noenhanced
unset key
unset colorbox
set palette maxcolors 12 defined (0 '#1b9e77', 1 '#d95f02', 2 '#7570b3', 3 '#e7298a', \
    4 '#66a61e', 5 '#e6ab02', 6 '#a6761d', 7 '#666666')
set cbrange [0:*]
set xrange [0:aspect]
set yrange [0:1]
set size ratio -1
unset xtics
unset ytics
set border lw 0.5
set margins 1,1,0.5,1.5
do for [r = 1:runs] {
  do for [k = 1:times] {
    set title sprintf('{/Symbol e} = %s, strain %s', word(energies, r), word(strains, (r - 1) * times + k)) font ',7'
    plot table index ((r - 1) * times + k - 1) using 1:2:(int($3) % 8) with lines lw 0.8 lc palette
  }
}
unset multiplot
