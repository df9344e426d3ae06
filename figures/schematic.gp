# Seed Fig. 15: the simulated system. A channel of width W between two walls (halfway
# bounce-back, no slip), periodic in x over L, the fluid driven by a uniform body force g that
# gives the cell-free profile u(y) = 4 u_m y (W - y) / W^2 (arrows), and the cells (a
# configuration of one run). Variables from rbc-plot: table, aspect (L/W), width_um,
# radius_um, label. Terminal and output are set by rbc-plot.
set title sprintf('The channel (%s)', label) font ',9'
unset key
set size ratio -1
set xrange [-0.05:aspect + 0.05]
set yrange [-0.25:1.25]
unset xtics
unset ytics
unset border
set style fill solid 0.25 noborder
set object 1 rectangle from -0.05,-0.08 to aspect + 0.05,0 fc rgb '#555555'
set object 2 rectangle from -0.05,1 to aspect + 0.05,1.08 fc rgb '#555555'
x0 = 0.15
amplitude = 0.6
do for [k = 1:9] {
  y = k / 10.0
  set arrow k from x0, y to x0 + amplitude * 4 * y * (1 - y), y head size 0.03,20 lw 0.8 lc rgb '#1f77b4'
}
set arrow 20 from aspect + 0.02, 0 to aspect + 0.02, 1 heads size 0.03,90 lw 0.6
set label 1 sprintf('W = %g {/Symbol m}m', width_um) at aspect + 0.04, 0.5 rotate by 90 center font ',8'
set label 2 'u(y) = 4 u_m y (W - y) / W^2' at x0, 1.17 font ',8'
set label 3 'periodic in x, length L' at aspect / 2, -0.17 center font ',8'
set label 4 'wall (no slip)' at aspect - 0.05, 1.17 right font ',8'
set label 5 sprintf('body force g {/Symbol \256}, R_0 = %g {/Symbol m}m', radius_um) at aspect / 2, 1.17 center font ',8'
set samples 200
plot '+' using (x0 + amplitude * 4 * ($0 / 199.0) * (1 - $0 / 199.0)):($0 / 199.0) with lines lw 1 lc rgb '#1f77b4', \
     table using 1:2 with lines lw 1 lc rgb '#c0392b'
