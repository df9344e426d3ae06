# Seed Fig. 2: membranes at phi = 0.2, Ca = 25, lambda = 10 for four adhesion energies at three times (irreversible aggregation).
# Body and variables: snapshots.gp.
figure_title = 'Aggregation at {/Symbol l} = 10'
load script_dir . '/snapshots.gp'
