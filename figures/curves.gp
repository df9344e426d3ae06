# Shared body of the observable-against-a-parameter figures (loaded by flux-hematocrit.gp and
# the others, which set ylabel, xlabel, panel_name, curve_name first). Variables from rbc-plot:
# table, fit_table, with_fit, panels, panel_labels, curve_counts, curve_offsets, curve_labels.
# One panel per word of panel_labels; in panel p the curves are blocks
# word(curve_offsets, p) ... + word(curve_counts, p) - 1 of table (points with error bars) and,
# with a fit, of fit_table (block 2b the fitted curve, 2b + 1 the optimum with its error).
rows = panels > 2 ? 2 : 1
columns = panels > 1 ? 2 : 1
set multiplot layout rows, columns title figure_title
set key bottom right font ',7' spacing 0.9
set xlabel xlabel
set ylabel ylabel
set grid lw 0.3
set offsets graph 0.02, graph 0.02, graph 0.05, graph 0.05
do for [p = 1:panels] {
  first = int(word(curve_offsets, p))
  n = int(word(curve_counts, p))
  set title sprintf('%s = %s', panel_name, word(panel_labels, p)) font ',9'
  if (with_fit) {
    plot for [c = first:first + n - 1] table index c using 1:2:3 with yerrorbars pt 7 ps 0.5 lc (c - first + 1) \
           title sprintf('%s = %s', curve_name, word(curve_labels, c + 1)), \
         for [c = first:first + n - 1] fit_table index 2 * c using 1:2 with lines lc (c - first + 1) notitle, \
         for [c = first:first + n - 1] fit_table index 2 * c + 1 using 1:2:3 with xerrorbars pt 6 ps 1.2 lc (c - first + 1) notitle
  } else {
    plot for [c = first:first + n - 1] table index c using 1:2:3 with yerrorlines pt 7 ps 0.5 lc (c - first + 1) \
           title sprintf('%s = %s', curve_name, word(curve_labels, c + 1))
  }
}
unset multiplot
