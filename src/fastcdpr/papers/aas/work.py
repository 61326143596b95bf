"""The work of the aas rules, estimated from the ``aas`` config section alone (the generic machinery:
:mod:`fastcdpr.workflow.work_estimate`; the types: :mod:`fastcdpr.core.work_limits`)."""

from __future__ import annotations

from fastcdpr.core.work_limits import Estimate, Factor, Part, n_arange, read_back

# Costs per unit, CPU seconds and bytes held, fitted to the peak RSS and CPU time in the logs of
# runs of each rule at the shipped config and at enlarged ones (2-core CI-like machine, 2026-12).
CATENARY_S = 4.0e-6  # one vectorised catenary solve (position x cable x s_0 sample), Newton to convergence
CATENARY_B = 800.0  # bytes per (position, cable, s_0 sample) of the R^2 study held at once
AAS_NODE_S = 6.0e-3  # one trajectory node solved alone by the three solvers of the timing table


def aas_estimates(aas: dict) -> list[Estimate]:
    tr = aas["trajectories"]
    nodes = Factor("nodes", tr["nodes"], ("aas.trajectories.nodes",))
    reps = Factor("timing runs (repeats + warm-up)", aas["timing"]["repeats"] + 1, ("aas.timing.repeats",))
    out = [Estimate("aas_tables", [
        Part("the trajectories (2 paths x 2 attitudes x 2 methods x 6 cables)", (Factor("cable solves", 48), nodes),
             "catenary solves", CATENARY_S * 20, CATENARY_B),
        Part("the node-by-node timings (2 paths, 3 solvers)", (Factor("paths", 2), nodes, reps), "nodes solved alone",
             AAS_NODE_S),
    ])]
    fv = aas["force_vs_length"]
    out.append(Estimate("aas_force_vs_length", [Part(
        "the s_0 samples", (Factor("samples", fv["samples"], ("aas.force_vs_length.samples",)), Factor("cables", 6)),
        "catenary solves", CATENARY_S * 20, CATENARY_B)]))
    lin = aas["linearity"]
    zen = Factor("zeniths", n_arange(0.0, lin["zenith_max_deg"] + 1e-9, lin["zenith_step_deg"]),
                 ("aas.linearity.zenith_step_deg", "aas.linearity.zenith_max_deg"))
    az = Factor("azimuths", n_arange(0.0, 360.0 - 1e-9, lin["azimuth_step_deg"]), ("aas.linearity.azimuth_step_deg",))
    s0 = Factor("s_0 samples", lin["s0_samples"], ("aas.linearity.s0_samples",))
    ranges = Factor("s_0 ranges", len(lin["s0_factor_ranges"]), ("aas.linearity.s0_factor_ranges",))
    out.append(Estimate("aas_linearity", [Part("the R^2 study", (ranges, zen, az, Factor("cables", 6), s0),
                                               "catenary solves", CATENARY_S, CATENARY_B,
                                               held=zen.count * az.count * 6 * s0.count,
                                               held_what="one s_0 range's catenaries")]))
    out.append(read_back("aas_figures", "the map of 1 - R^2", "the R^2 table read back", (ranges, zen, az, Factor("cables", 6))))
    return out
