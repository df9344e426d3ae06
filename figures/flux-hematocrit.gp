# Cell flux against hematocrit (fitted optimum marked): one panel per Ca, one curve per adhesion energy, error bars from block averaging.
# Body and variables: curves.gp.
figure_title = 'Cell flux against hematocrit (fitted optimum marked)'
xlabel = 'hematocrit {/Symbol f}'
ylabel = 'Q_c / Q_0'
panel_name = 'Ca'
curve_name = 'ε̄'
load script_dir . '/curves.gp'
