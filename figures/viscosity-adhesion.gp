# Seed Fig. 13: normalized viscosity [eta] against the adhesion energy at phi = 0.46, one curve
# per Ca. Body and variables: curves.gp.
figure_title = 'Normalized viscosity against adhesion energy'
xlabel = 'adhesion energy {/Symbol e}'
ylabel = '[{/Symbol h}] = ({/Symbol h}_{eff} - {/Symbol h}_0) / ({/Symbol h}_0 {/Symbol f})'
panel_name = '{/Symbol f}'
curve_name = 'Ca'
load script_dir . '/curves.gp'
