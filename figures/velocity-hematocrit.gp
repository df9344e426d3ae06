# Mean cell velocity against hematocrit: one panel per Ca, one curve per adhesion energy, error bars from block averaging.
# Body and variables: curves.gp.
figure_title = 'Mean cell velocity against hematocrit'
xlabel = 'hematocrit {/Symbol f}'
ylabel = '{/Symbol \341}v_c{/Symbol \361} / ū_0'
panel_name = 'Ca'
curve_name = 'ε̄'
load script_dir . '/curves.gp'
