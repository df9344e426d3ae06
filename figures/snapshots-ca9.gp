# Seed Fig. 7: last membrane snapshot at Ca = 9, lambda = 1, phi = 0.1 (left) and 0.4 (right), five adhesion energies.
# Body and variables: snapshots.gp.
figure_title = 'Configurations at Ca = 9'
load script_dir . '/snapshots.gp'
