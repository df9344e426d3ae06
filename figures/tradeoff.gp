# The speed-accuracy trade (issue 7, docs/accuracy.md): for each case (colour), every knob
# value's |change| against its knob's finest run (error bars: combined standard errors), against
# the CPU seconds per strain unit (log axis), labelled by knob and value; dashed lines: the case's
# run-to-run spread of single runs (replicas with other placement seeds).
# Variables from rbc-plot: table, replicas, cases, case_labels.
set multiplot layout 1, 2 title 'What each numerical shortcut costs (quick profile centre: R0 = 8, Re = 1, L/W = 4, TRT, tau_{out} = 1)' font ',10'
set logscale xy
set xlabel 'CPU s per strain unit'
set grid lw 0.3
set key top right font ',7'
set datafile separator whitespace
set xrange [0.2:30]
set yrange [0.01:400]
set ylabel '|Q_c/Q_0 - finest| (%)'
plot for [c = 0:cases - 1] table index c using 1:($2 > 0.01 ? $2 : 0.01):3 with yerrorbars pt 7 ps 0.5 lc (c + 1) \
       title word(case_labels, c + 1) noenhanced, \
     for [c = 0:cases - 1] table index c using 1:($2 > 0.01 ? $2 : 0.01):6 with labels noenhanced font ',6' offset 0, 0.6 tc lt (c + 1) notitle, \
     for [c = 0:cases - 1] replicas index c using (0.2):1:(29.8):(0) with vectors nohead dt 2 lc (c + 1) notitle
set ylabel '|[{/Symbol h}] - finest| (%)'
plot for [c = 0:cases - 1] table index c using 1:($4 > 0.01 ? $4 : 0.01):5 with yerrorbars pt 7 ps 0.5 lc (c + 1) \
       title word(case_labels, c + 1) noenhanced, \
     for [c = 0:cases - 1] table index c using 1:($4 > 0.01 ? $4 : 0.01):6 with labels noenhanced font ',6' offset 0, 0.6 tc lt (c + 1) notitle, \
     for [c = 0:cases - 1] replicas index c using (0.2):2:(29.8):(0) with vectors nohead dt 2 lc (c + 1) notitle
unset multiplot
