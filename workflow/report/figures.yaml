# Every figure of `rule all` in the Snakemake report: its category (paper) and subcategory
# (section), and the scorecard rows its caption shows (a regular expression that matches whole
# row ids of config/paper_values.yaml; a figure no paper has may have none). The caption text
# is workflow/report/<figure>.rst.
ufm_fig04_phimax:
  category: ufm
  subcategory: III.A Tilt limit
  rows: 'ufm\.(phi_max_preliminary.*|fig04_.*)'
ufm_fig05_sensitivity:
  category: ufm
  subcategory: III.B Sensitivity and optimum
  rows: 'ufm\.(sensitivity_.*|phi_max_optimised.*|optimum_.*)'
ufm_fig06_tensions:
  category: ufm
  subcategory: III.B Sensitivity and optimum
  rows: 'ufm\.tensions_.*'
ufm_mass_scan:
  category: ufm
  subcategory: Beyond the paper
  rows: 'ufm\.mass_.*'
aas_fig05_force_vs_length:
  category: aas
  subcategory: 3 Linear force relation
  rows: 'aas\.linearity_.*'
aas_fig06_fz_vs_fl:
  category: aas
  subcategory: 3 Linear force relation
  rows: 'aas\.linearity_.*'
aas_fig09_line:
  category: aas
  subcategory: 4 Trajectories
  rows: 'aas\.(table4_.*|attitude_factor)'
aas_fig10_circle:
  category: aas
  subcategory: 4 Trajectories
  rows: 'aas\.(table5_.*|attitude_factor)'
aas_linearity_map:
  category: aas
  subcategory: Beyond the paper
  rows: 'aas\.linearity_.*'
cdfp_fig06_planar_decomposition:
  category: cdfp
  subcategory: 3 Available wrench set
  rows: 'cdfp\.(planar_.*|aws_vertices_facets|method1_equals_method2)'
cdfp_fig07_planar_hyperplanes:
  category: cdfp
  subcategory: 3 Available wrench set
  rows: 'cdfp\.(planar_force_polygon|method1_equals_method2)'
cdfp_fig08_planar_aux:
  category: cdfp
  subcategory: 3 Available wrench set
  rows: 'cdfp\.fig08_.*'
cdfp_fig09_fmi_mmi:
  category: cdfp
  subcategory: 4.1 FMI and MMI without branch
  rows: 'cdfp\.((fmi|mmi)_.*|larger_at_multiples_of_60|centrosymmetric|ratio_50_to_centre)'
cdfp_fig10_hulls:
  category: cdfp
  subcategory: 4.1 FMI and MMI without branch
  rows: 'cdfp\.(fig10_tangent_points|weakest_direction|aws_vertices_facets)'
cdfp_fig12_one_branch:
  category: cdfp
  subcategory: 4.2-4.3 Auxiliary branches
  rows: 'cdfp\.aux1_(fmi|mmi|gain|requirement).*'
cdfp_fig14_three_branches:
  category: cdfp
  subcategory: 4.2-4.3 Auxiliary branches
  rows: 'cdfp\.aux3_.*'
cdfp_fig15abc_sweep:
  category: cdfp
  subcategory: 5 Simulation
  rows: 'cdfp\.(sweep_.*|aux1_force_jump.*|min_tension_30_50)'
cdfp_fig15def_wind_tensions:
  category: cdfp
  subcategory: 5 Simulation
  rows: 'cdfp\.wind_(min|share|max|mean)_.*'
cdfp_fig16_wind_force:
  category: cdfp
  subcategory: 5 Simulation
  rows: 'cdfp\.(davenport_filter|wind_readings)'
cdfp_geometry_profiles:
  category: cdfp
  subcategory: Beyond the paper
  rows: 'cdfp\.(table_a1|fit_profiles)'
cdfp_davenport_fit:
  category: cdfp
  subcategory: Beyond the paper
  rows: 'cdfp\.davenport_filter'
cdfp_wind_ensemble:
  category: cdfp
  subcategory: Beyond the paper
  rows: 'cdfp\.wind_(min|share|max|mean)_.*'
# Figs. 7-9 drawn at each configured tilt (ufm.disturbance.tilts_deg)
ufm_fig_disturbance_phi{phi}:
  category: ufm
  subcategory: IV Anti-disturbance
  rows: 'ufm\.disturbance_(min_phi.*|peaks|tracks_min_tension|weaker_at_larger_tilt)'
ufm_fig09_critical_wrenches_phi{phi}:
  category: ufm
  subcategory: IV Anti-disturbance
  rows: 'ufm\.disturbance_(forces_upward|readings)'
# Beyond the papers: each robot file named in config `robots:`
robots_{robot}_workspace:
  category: robots
  subcategory: Your own robots
robots_{robot}_view:
  category: robots
  subcategory: Your own robots
# The aas paper's sec. 4 comparison with measured forces (synthetic telemetry unless aas_telemetry.telemetry_file)
aas_telemetry_{figure}:
  category: aas
  subcategory: 4 Measured cable forces
  rows: 'aas\.table6_.*'
# Beyond the papers: each design file named in config `designs:`
design_{design}_convergence:
  category: designs
  subcategory: Your own designs
design_{design}_objective_map:
  category: designs
  subcategory: Your own designs
design_{front}_pareto_front:
  category: designs
  subcategory: Your own designs
