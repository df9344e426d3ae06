# Seed Fig. 10: membranes at phi = 0.46, Ca = 25, lambda = 1 for four adhesion energies at three times.
# Body and variables: snapshots.gp.
figure_title = 'Dense suspension'
load script_dir . '/snapshots.gp'
