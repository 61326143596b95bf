"""Timing of the auxiliary-branch optimisers and the wind simulation on the CDFP (not a test).

    .venv/bin/python benchmarks/bench_auxiliary.py [--workers 2] [--skip-lp-map]

Prints one table: the exact one-branch optimum on the full 360 x 51 (theta, zenith) map
(set-up of the facets included), the three-branch LP map (HiGHS, process pool), one 1800 s
wind run of the three schemes at dt = 0.1 s, and a 200-seed ensemble (statistics only).
"""

import argparse
import time

import numpy as np
from common import config, config_cdfp

from fastcdpr.core import auxiliary as aux
from fastcdpr.papers.cdfp import branches as cb
from fastcdpr.papers.cdfp import wind as W
from fastcdpr.papers.cdfp.mechanism import grid_rad
from fastcdpr.papers.cdfp.aux_study import branch_sets
from fastcdpr.papers.cdfp.settings import Auxiliary


def timed(fn):
    t0 = time.perf_counter()
    out = fn()
    return out, time.perf_counter() - t0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--skip-lp-map", action="store_true")
    args = ap.parse_args()
    d = np.deg2rad
    cdfp = config_cdfp()
    auxiliary = Auxiliary.from_config(config()["cdfp"]["auxiliary"])
    mg, mmi_min = cdfp.weight_N, auxiliary.mmi_min_mgr * cdfp.moment_unit_Nm
    sets = branch_sets(auxiliary, mg)
    one, three = sets["one"], sets["three"]
    th, ze = grid_rad(1.0, 360.0, False), grid_rad(1.0, 50.0, True)
    TH, ZE = np.meshgrid(th, ze, indexing="ij")
    n_map = TH.size
    rows = []

    def one_map():
        am, _, _ = cb.cdfp_affine_margins(cdfp, one, TH, ZE)
        return aux.optimize_one_branch(am, one.force_min_N, one.force_max_N, mmi_min)

    _, t1 = timed(one_map)
    rows.append(("one branch, exact, full map", f"{n_map} poses", t1, t1 / n_map))

    if not args.skip_lp_map:
        am3, _, _ = cb.cdfp_affine_margins(cdfp, three, TH, ZE)
        _, t3 = timed(
            lambda: aux.optimize_branches_lp(
                am3, three.force_min_N, three.force_max_N, mmi_min, mg, workers=args.workers
            )
        )
        rows.append((f"three branches, LP, full map ({args.workers} workers)", f"{n_map} poses", t3, t3 / n_map))

    spectrum = W.DavenportSpectrum(20.7, 0.003, 1200.0)
    (fit, tf) = timed(lambda: W.fit_davenport_filter(spectrum, 4, 1e-4, 5.0))
    rows.append(("Davenport filter fit (4 poles)", f"{fit.max_error_db:.2f} dB max", tf, tf))
    model = W.WindModel(20.7, 30.0, W.rho_cd_from_force(7870.0, 20.7, 30.0), 0.0, d(1.0))
    schemes = W.prepare_schemes(cdfp, d(30.0), d(50.0), [("0", None), ("1", one), ("3", three)], mmi_min)
    n_steps = 18000
    _, tw = timed(
        lambda: W.simulate_wind(cdfp, model, fit.filter, d(30.0), d(50.0), schemes, [0], 1800.0, 0.1, 1200.0)
    )
    rows.append(("wind run, 1800 s at 0.1 s, 3 schemes", f"{n_steps} steps", tw, tw / n_steps))
    _, te = timed(
        lambda: W.simulate_wind(
            cdfp, model, fit.filter, d(30.0), d(50.0), schemes, range(200), 1800.0, 0.1, 1200.0, keep=False
        )
    )
    rows.append(("wind ensemble, 200 seeds, stats only", "200 runs", te, te / 200))

    print(f"{'case':50s} {'size':>16s} {'total s':>10s} {'per item ms':>12s}")
    for name, size, total, per in rows:
        print(f"{name:50s} {size:>16s} {total:10.3f} {per * 1e3:12.4f}")


if __name__ == "__main__":
    main()
