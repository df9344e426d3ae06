# Shared body of the observable-against-a-parameter figures (loaded by flux-hematocrit.gp and
# the others, which set ylabel, xlabel, panel_name, curve_name first). Variables from rbc-plot:
# table, fit_table, with_fit, panels, panel_labels, curve_counts, curve_offsets, curve_labels.
# One panel per word of panel_labels; in panel p the curves are blocks
# word(curve_offsets, p) ... + word(curve_counts, p) - 1 of table (points with error bars) and,
# with a fit, of fit_table (block 2b the fitted curve, 2b + 1 the optimum with its error).
# A script may set log_x = 1 first: x = 0 (no adhesion) is then drawn at a quarter of the
# smallest positive x (min_positive_x, from rbc-plot), labelled 0 (where has_zero_x). With a right_axis label
# the right axis shows (y - 1)/phi ([eta] from eta_eff/eta0 at the runs' mean_hematocrit).
if (!exists('log_x')) log_x = 0
zero_x = log_x ? min_positive_x / 4 : 0
px(x) = (log_x && x <= 0) ? zero_x : x
rows = panels > 2 ? 2 : 1
columns = panels > 1 ? 2 : 1
set multiplot layout rows, columns title figure_title scale 1, 0.95 offset 0, -0.005
set key outside top center horizontal font ',9' samplen 1.5 spacing 1.1
set xlabel xlabel
set ylabel ylabel
set grid lw 0.3
set offsets graph 0.02, graph 0.02, graph 0.05, graph 0.05
# A log axis spans the data, padded by a quarter on either side (autoscaled, it would widen to
# whole decades: Ca from 0.9 would start at 0.1).
if (log_x) { stats table using (px($1)) nooutput; set xrange [STATS_min / 1.25 : STATS_max * 1.25]; \
  set logscale x; set xtics 10**ceil(log10(min_positive_x)), 10; \
  if (has_zero_x) { set xtics add ('0' zero_x) } }
if (exists('right_axis')) { set link y2 via (y - 1) / mean_hematocrit inverse 1 + mean_hematocrit * y; \
  set y2label right_axis; set ytics nomirror }
# A readable tic step for a span (gnuplot's own for a linked axis can leave a single tic).
nice_step(span) = (r = span / 5 / 10**floor(log10(span / 5)), \
                   (r < 1.5 ? 1 : r < 3.5 ? 2 : r < 7.5 ? 5 : 10) * 10**floor(log10(span / 5)))
do for [p = 1:panels] {
  first = int(word(curve_offsets, p))
  n = int(word(curve_counts, p))
  set title sprintf('%s = %s', panel_name, word(panel_labels, p)) font ',9'
  if (exists('right_axis')) {
    lo = 1e300; hi = -1e300
    do for [c = first:first + n - 1] {
      stats table index c using 2 nooutput
      lo = STATS_min < lo ? STATS_min : lo
      hi = STATS_max > hi ? STATS_max : hi
    }
    set y2tics nice_step(hi > lo ? (hi - lo) / mean_hematocrit : 1)
  }
  if (with_fit) {
    plot for [c = first:first + n - 1] table index c using (px($1)):2:3 with yerrorbars pt 7 ps 0.5 lc (c - first + 1) \
           title sprintf('%s = %s', curve_name, word(curve_labels, c + 1)), \
         for [c = first:first + n - 1] fit_table index 2 * c using 1:2 with lines lc (c - first + 1) notitle, \
         for [c = first:first + n - 1] fit_table index 2 * c + 1 using 1:2:3 with xerrorbars pt 6 ps 1.2 lc (c - first + 1) notitle
  } else {
    plot for [c = first:first + n - 1] table index c using (px($1)):2:3 with yerrorlines pt 7 ps 0.5 lc (c - first + 1) \
           title sprintf('%s = %s', curve_name, word(curve_labels, c + 1))
  }
}
unset multiplot
