# What the papers report, for the scorecard (results/scorecard.md).
# One entry per reproduced number or claim:
#   id              the measure in fastcdpr.scorecard that computes ours
#   paper, where    short paper name (ufm / aas / cdfp) and table / figure / section
#   quantity, unit  what is compared
#   value           the paper's number, true/false for a claim, or null for a figure-only feature
#   tolerance       allowed |ours - paper| (tolerance_kind abs, default) or relative (rel)
#   note            reading of the paper or of the comparison
#   known_deviation why ours differs, shown when ours is outside the tolerance

- id: ufm.phi_max_preliminary
  paper: ufm
  where: Sec. III.A, Fig. 4
  quantity: phi_Max of the preliminary design (min over theta of phi_max)
  value: 38.35
  unit: deg
  tolerance: 0.2
  note: >-
    Exact search (scan + bisection to 1e-5 deg) at m = 3000 kg (inferred, see config). The
    0.06 deg gap is within what the unstated mass allows: phi_Max = 38.35 is reached at about
    3081 kg (FINDINGS.md).

- id: ufm.phi_max_preliminary_pso
  paper: ufm
  where: Sec. III.A, eq. (14)
  quantity: phi_Max of the preliminary design by PSO on eq. (14), as the paper computed it
  value: 38.35
  unit: deg
  tolerance: 0.2
  note: PSO runs on every 10th azimuth only; the exact search covers every degree.

- id: ufm.fig04_threefold
  paper: ufm
  where: Fig. 4
  quantity: phi_max(theta) has three-fold symmetry (pulleys every 120 deg)
  value: true
  note: Measured as the largest change of phi_max under a 120-deg shift of theta.

- id: ufm.fig04_minima
  paper: ufm
  where: Fig. 4
  quantity: azimuths of the minima of phi_max(theta)
  value: null
  text: figure only
  note: The text gives no azimuth for the minima; ours lie where a lower-bound tension binds.
