# Shared body of the snapshot figures: membranes coloured by cell, one row per adhesion energy
# (ascending, top to bottom), one column per time or hematocrit; the channel 0 <= y/W <= 1 and
# 0 <= x/W < L/W. Variables from rbc-plot: table (one data block per panel, row after row),
# rows, columns, title_1 ... title_<rows*columns>, aspect (L/W), label; from the figure's
# script: figure_title. Terminal and output are set by rbc-plot.
set multiplot layout rows,columns title sprintf('%s (%s)', figure_title, label) font ',9'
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
set margins 1,1,0.5,2.5
do for [k = 1:rows * columns] {
  set title value(sprintf('title_%d', k)) font ',7'
  plot table index (k - 1) using 1:2:(int($3) % 8) with lines lw 0.8 lc palette
}
unset multiplot
