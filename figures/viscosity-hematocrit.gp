# Normalized viscosity against hematocrit: one panel per Ca, one curve per adhesion energy, error bars from block averaging.
# Body and variables: curves.gp.
figure_title = 'Normalized viscosity against hematocrit'
xlabel = 'hematocrit {/Symbol f}'
ylabel = '[{/Symbol h}] = ({/Symbol h}_{eff} - {/Symbol h}_0) / ({/Symbol h}_0 {/Symbol f})'
panel_name = 'Ca'
curve_name = 'ε̄'
load script_dir . '/curves.gp'
