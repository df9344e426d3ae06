# Seed Fig. 5: the maximal cell flux over phi against the adhesion energy (log axis), one curve
# per Ca: points are the maxima over phi where the data peak (rbc-fit hematocrit's
# data_extreme; error bars: their bootstrapped errors), lines the quadratic in ln eps_bar
# through them (rbc-fit adhesion), open circles eps_bar* (horizontal bars: its error).
# eps_bar = 0 is drawn at a quarter of the smallest positive eps_bar, labelled 0.
# Variables from rbc-plot: table, fit_table, curves, curve_labels, min_positive_x; figure_title
# from a script that loads this one (adhesion-range.gp).
zero_x = min_positive_x / 4
px(x) = x <= 0 ? zero_x : x
if (!exists('figure_title')) figure_title = 'Maximal cell flux against adhesion energy'
set title figure_title
set xlabel 'adhesion energy ε̄'
set ylabel 'max_{/Symbol f} Q_c / Q_0'
set logscale x
set xtics 10**ceil(log10(min_positive_x)), 10
set xtics add ('0' zero_x)
set grid lw 0.3
# The legend right of the plot, off the data.
set key outside right top vertical font ',9' samplen 1.5 spacing 1.1
set offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05
plot for [c = 0:curves - 1] table index c using (px($1)):2:3 with yerrorbars pt 7 ps 0.6 lc (c + 1) \
       title sprintf('Ca = %s', word(curve_labels, c + 1)), \
     for [c = 0:curves - 1] fit_table index 2 * c using 1:2 with lines lc (c + 1) notitle, \
     for [c = 0:curves - 1] fit_table index 2 * c + 1 using 1:2:3 with xerrorbars pt 6 ps 1.4 lc (c + 1) notitle
