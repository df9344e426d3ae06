# Seed Fig. 8: streamlines in the frame moving with the cells (contours of the stream function
# psi / (U W), U the cells' mean velocity at that instant) over the membranes, one panel per
# adhesion energy (ascending, top to bottom). Variables from rbc-plot: psi_table, cells_table
# (one block per panel), contour_stem (where the contour lines are written), rows,
# title_1 ... title_<rows>, aspect (L/W), label. Terminal and output are set by rbc-plot.
# The contour lines are made first (gnuplot's contouring of each panel's grid into a table).
set contour base
unset surface
set view map
set cntrparam linear
set cntrparam levels auto 16
do for [k = 1:rows] {
  set table sprintf('%s-%d.dat', contour_stem, k)
  splot psi_table index (k - 1) using 1:2:3 with lines notitle
  unset table
}
unset contour
set multiplot layout rows,1 title sprintf('Streamlines in the frame of the cells (%s)', label) font ',9'
unset key
set xrange [0:aspect]
set yrange [0:1]
set size ratio -1
unset xtics
unset ytics
set border lw 0.5
set margins 1,1,0.5,2.5
do for [k = 1:rows] {
  set title value(sprintf('title_%d', k)) font ',7'
  plot sprintf('%s-%d.dat', contour_stem, k) using 1:2 with lines lw 0.5 lc rgb '#777777', \
       cells_table index (k - 1) using 1:2 with lines lw 1.0 lc rgb '#c0392b'
}
unset multiplot
