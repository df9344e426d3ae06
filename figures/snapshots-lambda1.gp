# Seed Fig. 1: membranes at phi = 0.2, Ca = 25, lambda = 1 for four adhesion energies at three times (reversible aggregation).
# Body and variables: snapshots.gp.
figure_title = 'Aggregation at {/Symbol l} = 1'
load script_dir . '/snapshots.gp'
