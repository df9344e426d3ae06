# Beyond the seed (make study-adhesion-range): seed Fig. 5 over the extended adhesion ladder of
# study/adhesion-range.toml; the same plot as flux-adhesion.gp.
figure_title = 'Maximal cell flux against adhesion energy, the ladder extended'
load script_dir.'/flux-adhesion.gp'
