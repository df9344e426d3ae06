# Seed Fig. 14: effective viscosity eta_eff/eta0 (left axis) and [eta] (right axis) against Ca
# (log axis) at phi = 0.4, one panel per viscosity contrast, one curve per adhesion energy.
# Body and variables: curves.gp.
figure_title = 'Shear thinning at {/Symbol f} = 0.4'
xlabel = 'capillary number Ca'
ylabel = '{/Symbol h}_{eff} / {/Symbol h}_0'
panel_name = '{/Symbol l}'
curve_name = 'ε̄'
log_x = 1
right_axis = '[{/Symbol h}] = ({/Symbol h}_{eff} / {/Symbol h}_0 - 1) / {/Symbol f}'
load script_dir . '/curves.gp'
