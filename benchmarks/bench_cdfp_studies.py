"""Timing of the CDFP study jobs against the library at a reference revision (not a test).

    .venv/bin/python benchmarks/bench_cdfp_studies.py [--revision c477206] [--repeat 3] [--only margins ...]

For each job of rules cdfp_margins, cdfp_geometry_fit, cdfp_geometry_profiles, cdfp_aux_margins, cdfp_aux_timings,
cdfp_wind_readings, cdfp_wind and cdfp_wind_ensemble_shard: the library call of its script
on the shipped config (the config geometry in place of the fitted one), today's code and the
code at ``--revision`` (the start of issue 12's CDFP work) alternately in this process, the
best of ``--repeat``; then the imports of each job's script, each in a fresh interpreter.
The outputs of the two revisions are compared too (bit for bit). One BLAS thread, as the
rules run with one thread (cdfp_aux_margins and cdfp_aux_timings use two LP processes).
"""

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import argparse  # noqa: E402
import subprocess  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402

import pandas as pd  # noqa: E402
from common import ROOT, STUDIES_REVISION, config, reference  # noqa: E402

from fastcdpr.papers.cdfp import study as new_cdfp  # noqa: E402
from fastcdpr.papers.cdfp import aux_study as new_aux  # noqa: E402

IMPORTS = {  # what each job's script imports before its library call
    "cdfp_margins": "fastcdpr.core.io, fastcdpr.workflow.logs, fastcdpr.papers.cdfp.study",
    "cdfp_aux_margins": "fastcdpr.core.io, fastcdpr.workflow.logs, fastcdpr.papers.cdfp.study, fastcdpr.papers.cdfp.aux_study",
    "cdfp_wind_readings": "fastcdpr.core.io, fastcdpr.workflow.logs, fastcdpr.papers.cdfp.aux_study, scipy.signal",
}


def jobs(study, aux, c: dict) -> dict:
    """{job: call} for one revision's ``studies.cdfp`` and ``studies.cdfp_aux`` modules."""
    cd, _ = aux.adopted_cdfp(c["model"], c["pitch_schedule"], c["geometry"], None)
    grid, maps = {k: c["maps"][k] for k in ("theta_step_deg", "zenith_step_deg", "zenith_max_deg")}, c["maps"]
    if hasattr(study, "MapGrid"):  # this revision's studies take the typed grid (older ones a dict)
        grid, maps = study.MapGrid.from_config(grid), study.MapGrid.from_config(maps)
    branches = {k: c["auxiliary"][k] for k in ("mmi_min_mgr", "one_branch", "three_branches")}
    servo = {k: c["sweep"][k] for k in ("servo_noise_N", "servo_noise_kind")}
    wind = {k: v for k, v in c["wind"].items() if k not in ("davenport", "ensemble_seeds", "readings_seeds", "readings")}
    settings = getattr(aux, "WindSettings", None)  # this revision's wind settings are typed (older ones a dict)
    build = settings.from_config if settings else aux.wind_settings
    if settings:
        from fastcdpr.papers.cdfp.settings import wind_readings_from_config as readings
    s = build(wind, servo)
    filt = aux.fit_filter(build(c["wind"], servo)).filter
    fit = {k: v for k, v in c["fit"].items() if k != "profiles"}
    best = {k: c["geometry"][k] for k in study.GEOMETRY_KEYS}
    profiles = (c["constraints"], c["fit"])
    if hasattr(study, "GeometryFit"):  # this revision's fit takes typed settings (older ones dicts)
        fit, profiles = study.GeometryFit.from_config(fit, c["constraints"]), (study.GeometryFit.from_config(c["fit"], c["constraints"]),)
    shard_seeds = range(min(int(c["wind"]["ensemble_seeds"]), config()["shards"]["cdfp_wind_ensemble_seeds"]))  # the first job
    lp = branches | {"slsqp": c["auxiliary"]["slsqp"], "lp": c["auxiliary"]["lp"]}
    if hasattr(aux, "Auxiliary"):  # this revision's studies take typed settings (older ones dicts)
        branches, lp = aux.Auxiliary.from_config(branches), aux.Auxiliary.from_config(lp)
    return {
        "cdfp_margins": lambda: study.margins_study(cd, maps),
        "cdfp_geometry_fit": lambda: study.geometry_fit_tables(c["model"], c["pitch_schedule"], c["constraints"], fit, grid),
        "cdfp_geometry_profiles": lambda: study.geometry_profile_table(
            c["model"], c["pitch_schedule"], *profiles, grid, best),
        "cdfp_aux_margins": lambda: aux.aux_margins_study(cd, lp, *study.pose_grid_deg(grid)),
        "cdfp_aux_timings": lambda: aux.aux_timing_table(
            cd, branches, study.pose_grid_deg(grid), s, filt, int(c["wind"]["ensemble_seeds"]),
            int(c["auxiliary"]["timing_repeats"]), c["auxiliary"]["lp"]["workers"]),
        "cdfp_wind_readings": lambda: aux.readings_table(
            cd, branches, *([readings(c["wind"], servo)] if settings else [c["wind"], servo]),
            int(c["wind"]["readings_seeds"])),
        "cdfp_wind": lambda: aux.wind_table(aux.run_wind(cd, branches, s, filt, [0], keep=True), aux.wind_model(s)),
        "cdfp_wind_ensemble_shard": lambda: aux.ensemble_table(
            aux.run_wind(cd, branches, s, filt, shard_seeds, keep=False), shard_seeds),
    }  # fmt: skip


def same(a, b) -> str:
    """Whether two job outputs are equal bit for bit (timing tables: their columns only)."""
    a, b = (x if isinstance(x, tuple) else (x,) for x in (a, b))
    if "seconds" in a[0]:
        return "columns only (timings)" if list(a[0].columns) == list(b[0].columns) else "COLUMNS DIFFER"
    return "bit-identical" if all(isinstance(x, pd.DataFrame) and x.equals(y) for x, y in zip(a, b)) else "DIFFERENT"


def import_time(modules: str, path: str, repeat: int) -> float:
    """Best wall time (s) of a fresh interpreter importing ``modules`` from ``path``."""
    code = f"import sys, time; sys.path.insert(0, {path!r}); t = time.perf_counter(); import {modules}; " \
           "print(time.perf_counter() - t)"  # fmt: skip
    return min(float(subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout)
               for _ in range(repeat))  # fmt: skip


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--revision", default=STUDIES_REVISION)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--only", nargs="*")
    args = ap.parse_args()
    c = config()["cdfp"]
    old_study, old_aux = reference("studies.cdfp", args.revision), reference("studies.cdfp_aux", args.revision)
    new, old = jobs(new_cdfp, new_aux, c), jobs(old_study, old_aux, c)
    print(f"{'job':28s} {args.revision + ' s':>12s} {'now s':>8s} {'ratio':>7s}  outputs")
    for name in args.only or new:
        times, outputs = {"old": [], "new": []}, {}
        for _ in range(args.repeat):  # alternately, so that both see the same load
            for version, fn in (("old", old[name]), ("new", new[name])):
                t0 = time.perf_counter()
                outputs[version] = fn()
                times[version].append(time.perf_counter() - t0)
        t_old, t_new = min(times["old"]), min(times["new"])
        print(f"{name:28s} {t_old:12.3f} {t_new:8.3f} {t_old / t_new:7.2f}  {same(outputs['new'], outputs['old'])}")
    package = sys.modules[old_study.__name__.split(".")[0]].__path__[0].rsplit("/", 1)[0]
    print(f"\n{'imports of':28s} {args.revision + ' s':>12s} {'now s':>8s} {'ratio':>7s}")
    for job, modules in IMPORTS.items():
        before = import_time(modules.replace("fastcdpr.", f"fastcdpr_{args.revision}."), package, args.repeat)
        now = import_time(modules, str(ROOT / "src"), args.repeat)
        print(f"{job:28s} {before:12.3f} {now:8.3f} {before / now:7.2f}")


if __name__ == "__main__":
    main()
