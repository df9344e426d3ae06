# Cell-free channel: simulated velocity profile against Poiseuille's.
# Variables from rbc-plot: table, l2_error, label; terminal and output are set by rbc-plot.
set xlabel 'y / W'
set ylabel 'u_x / u_m'
set key bottom center
set grid
set title sprintf('Cell-free channel (%s): relative L2 error %s', label, l2_error) noenhanced
plot table using 1:4 with lines lw 2 lc rgb '#444444' title 'analytic 4 y/W (1 - y/W)', \
     table using 1:2:3 with yerrorbars pt 7 ps 0.5 lc rgb '#c0392b' title 'simulated (steady mean)'
