# The speed-accuracy trade (docs/accuracy.md): for each case (colour), every knob
# value's |change| against its knob's finest run (error bars: combined standard errors), against
# the CPU seconds per strain unit (log axis), labelled by knob and value; dashed lines: the case's
# run-to-run spread of single runs (replicas with other placement seeds).
# Variables from rbc-plot: table, replicas, cases, case_labels, centre (the knobs' central values),
# xmin and xmax (the plotted costs' range, widened).
set multiplot layout 1, 2 title sprintf('What each numerical shortcut costs (centre: %s)', centre) font ',10'
set logscale xy
set xlabel 'CPU s per strain unit'
set grid lw 0.3
set key top right font ',7'
set datafile separator whitespace
set xrange [xmin:xmax]
# 1-2-5 ticks: the range may span less than a decade.
do for [k = -3:4] { set xtics add (sprintf('%g', 2 * 10.0**k) 2 * 10.0**k, sprintf('%g', 5 * 10.0**k) 5 * 10.0**k) }
set format x '%g'
set yrange [0.01:400]
set ylabel '|Q_c/Q_0 - finest| (%)'
plot for [c = 0:cases - 1] table index c using 1:($2 > 0.01 ? $2 : 0.01):3 with yerrorbars pt 7 ps 0.5 lc (c + 1) \
       title word(case_labels, c + 1) noenhanced, \
     for [c = 0:cases - 1] table index c using 1:($2 > 0.01 ? $2 : 0.01):6 with labels noenhanced font ',6' offset 0, 0.6 tc lt (c + 1) notitle, \
     for [c = 0:cases - 1] replicas index c using (xmin):1:(xmax - xmin):(0) with vectors nohead dt 2 lc (c + 1) notitle
set ylabel '|[{/Symbol h}] - finest| (%)'
plot for [c = 0:cases - 1] table index c using 1:($4 > 0.01 ? $4 : 0.01):5 with yerrorbars pt 7 ps 0.5 lc (c + 1) \
       title word(case_labels, c + 1) noenhanced, \
     for [c = 0:cases - 1] table index c using 1:($4 > 0.01 ? $4 : 0.01):6 with labels noenhanced font ',6' offset 0, 0.6 tc lt (c + 1) notitle, \
     for [c = 0:cases - 1] replicas index c using (xmin):2:(xmax - xmin):(0) with vectors nohead dt 2 lc (c + 1) notitle
unset multiplot
