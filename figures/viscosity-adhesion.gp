# Seed Fig. 13: normalized viscosity [eta] against the adhesion energy (log axis) at
# phi = 0.46, one curve per Ca, with the fitted minimum (rbc-fit viscosity: quadratic in
# ln eps_bar; open circles, horizontal bars: its error). Body and variables: curves.gp.
figure_title = 'Normalized viscosity against adhesion energy'
xlabel = 'adhesion energy ε̄'
ylabel = '[{/Symbol h}] = ({/Symbol h}_{eff} - {/Symbol h}_0) / ({/Symbol h}_0 {/Symbol f})'
panel_name = '{/Symbol f}'
curve_name = 'Ca'
log_x = 1
load script_dir . '/curves.gp'
