# Seed Fig. 6: last membrane snapshot at Ca = 0.9, lambda = 1, phi = 0.1 (left) and 0.4 (right), four adhesion energies.
# Body and variables: snapshots.gp.
figure_title = 'Configurations at Ca = 0.9'
load script_dir . '/snapshots.gp'
