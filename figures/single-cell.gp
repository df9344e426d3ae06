# One cell in shear: outlines at up to six times (3.5 R0 apart) for lambda_low (top) and lambda_high (middle), node 0
# marked, and the inclination of the long axis against strain (bottom).
# Variables from rbc-plot: shapes_low, shapes_high, times_low, times_high, lambda_low,
# lambda_high, angle_table, label; terminal and output are set by rbc-plot.
set multiplot layout 3,1 title sprintf('Single cell in shear (%s)', label) noenhanced
set size ratio -1
unset key
set xrange [-1.9:19.4]
set yrange [-1.6:1.6]
unset xtics
set ytics 1
set ylabel '(y - y_c)/R0'
set title sprintf('{/Symbol l} = %s at strain %s', lambda_low, times_low)
plot shapes_low using 1:2 with lines lw 2 lc rgb '#2c7fb8', \
     shapes_low using ($3 > 0 ? $1 : 1/0):2 with points pt 7 ps 0.8 lc rgb '#d95f0e'
set title sprintf('{/Symbol l} = %s at strain %s', lambda_high, times_high)
plot shapes_high using 1:2 with lines lw 2 lc rgb '#31a354', \
     shapes_high using ($3 > 0 ? $1 : 1/0):2 with points pt 7 ps 0.8 lc rgb '#d95f0e'
set size noratio
set autoscale
set xtics
set ytics auto
set key top right
set xlabel 'strain {/Symbol g}t'
set ylabel 'inclination / {/Symbol p}'
set title 'long-axis angle (unwrapped)'
set grid
plot angle_table index 0 using 1:2 with lines lw 2 lc rgb '#2c7fb8' title sprintf('{/Symbol l} = %s', lambda_low), \
     angle_table index 1 using 1:2 with lines lw 2 lc rgb '#31a354' title sprintf('{/Symbol l} = %s', lambda_high)
unset multiplot
