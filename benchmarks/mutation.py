"""Mutation score of the core modules (not a test, not in CI): how many seeded mutants of each
module its unit tests kill.

    .venv/bin/python benchmarks/mutation.py [--revision REV] [--mutants 40] [--seed 22] [--module NAME ...]

For each module below, cosmic-ray (installed by this script into a scratch venv in the work
folder, at the version pinned here; it is no dependency of the project) lists every mutant of
the module's source (operators replaced, comparisons flipped, constants changed, ...); a seeded
sample of ``--mutants`` of them (all with ``--mutants 0``) is run against the module's test
files, one mutant at a time, in a copy of ``--revision`` (``git archive``, default HEAD) under
``--work`` (default a new temporary folder). Tests run with this repository's ``.venv`` Python,
the copy first on ``PYTHONPATH``. Prints killed / survived per module and writes each
surviving mutant's diff to ``<work>/survivors_<module>.txt``, to be judged by hand: a survivor
is a gap in the tests or an equivalent mutant (one that changes no result). CPU-heavy: about
10-20 s per mutant on a 2-core machine (each runs the module's test files once).
"""

import argparse
import json
import os
import random
import sqlite3
import subprocess
import sys
import tempfile
from pathlib import Path

COSMIC_RAY = "cosmic-ray==8.7.0"
ROOT = Path(__file__).resolve().parents[1]
MODULES = {  # module -> the test files that run against it
    "tension_distribution": ("src/fastcdpr/core/tension_distribution.py",
                             ["tests/test_tension_distribution.py", "tests/test_solver_properties.py"]),
    "robots/model": ("src/fastcdpr/core/robots/model.py", ["tests/test_robots.py", "tests/test_robot_model.py", "tests/test_outlet.py", "tests/test_api.py"]),
    "wrench_sets": ("src/fastcdpr/core/wrench_sets.py", ["tests/test_wrench_sets.py"]),
    "cables/catenary": ("src/fastcdpr/core/cables/catenary.py", ["tests/test_catenary.py"]),
}


def _copy(revision: str, work: Path) -> None:
    archive = subprocess.run(["git", "-C", str(ROOT), "archive", revision], check=True, capture_output=True).stdout
    subprocess.run(["tar", "-x", "-C", str(work)], input=archive, check=True)


def _cosmic_ray(work: Path) -> Path:
    venv = work / "cosmic-ray-venv"
    if not (venv / "bin" / "cosmic-ray").exists():
        subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
        subprocess.run([str(venv / "bin" / "python"), "-m", "pip", "install", "--quiet", COSMIC_RAY], check=True)
    return venv / "bin" / "cosmic-ray"


def _sample(session: Path, mutants: int, seed: int) -> int:
    """Keep a seeded sample of ``mutants`` work items (in source order, so the sample does not
    depend on cosmic-ray's random job ids); returns how many mutants there were."""
    db = sqlite3.connect(session)
    rows = db.execute("SELECT job_id FROM mutation_specs ORDER BY start_pos_row, start_pos_col, operator_name, "
                      "operator_args, occurrence").fetchall()
    keep = {r[0] for r in rows} if mutants <= 0 else set(random.Random(seed).sample([r[0] for r in rows], min(mutants, len(rows))))
    drop = [(r[0],) for r in rows if r[0] not in keep]
    db.executemany("DELETE FROM mutation_specs WHERE job_id = ?", drop)
    db.executemany("DELETE FROM work_items WHERE job_id = ?", drop)
    db.commit()
    return len(rows)


def run_module(name: str, work: Path, cosmic_ray: Path, mutants: int, seed: int) -> None:
    source, tests = MODULES[name]
    tests = [t for t in tests if (work / t).exists()]
    tag = name.replace("/", "_")
    config, session = work / f"{tag}.toml", work / f"{tag}.sqlite"
    command = f"{sys.executable} -m pytest -x -q -p no:cacheprovider {' '.join(tests)}"
    config.write_text(f'[cosmic-ray]\nmodule-path = "{source}"\ntimeout = 300.0\nexcluded-modules = []\n'
                      f"test-command = {json.dumps(command)}\n\n[cosmic-ray.distributor]\nname = \"local\"\n")
    session.unlink(missing_ok=True)
    env = dict(os.environ, PYTHONPATH=str(work / "src"), OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1")
    subprocess.run([str(cosmic_ray), "init", str(config), str(session)], cwd=work, env=env, check=True)
    (work / f"{tag}.count").write_text(str(_sample(session, mutants, seed)))
    subprocess.run([str(cosmic_ray), "exec", str(config), str(session)], cwd=work, env=env, check=True)


def report(name: str, work: Path) -> str:
    """One line of killed / survived for the module's session in ``work``; writes the
    survivors' diffs to ``survivors_<module>.txt``."""
    tag = name.replace("/", "_")
    db = sqlite3.connect(work / f"{tag}.sqlite")
    results = db.execute("SELECT r.test_outcome, r.diff, s.start_pos_row, s.operator_name "
                         "FROM work_results r JOIN mutation_specs s USING (job_id) ORDER BY s.start_pos_row").fetchall()
    survivors = [r for r in results if r[0].lower() == "survived"]  # the others: killed (incompetent ones too)
    (work / f"survivors_{tag}.txt").write_text(
        "".join(f"--- line {row} {op}\n{diff}\n" for _, diff, row, op in survivors))
    tests = [t for t in MODULES[name][1] if (work / t).exists()]
    count = work / f"{tag}.count"
    return (f"{name:<22} {len(results) - len(survivors):>3} of {len(results):>3} killed ({len(survivors)} survive; "
            f"{count.read_text() if count.exists() else '?'} mutants in all; tests: {', '.join(tests)})")


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--revision", default="HEAD")
    parser.add_argument("--mutants", type=int, default=40, help="seeded sample per module (0: all)")
    parser.add_argument("--seed", type=int, default=22)
    parser.add_argument("--module", action="append", choices=sorted(MODULES), help="default: all four")
    parser.add_argument("--work", type=Path, help="work folder (default: a new temporary one)")
    parser.add_argument("--report", action="store_true", help="only report the sessions already in --work")
    args = parser.parse_args(argv)
    work = args.work or Path(tempfile.mkdtemp(prefix="fastcdpr-mutation-"))
    work.mkdir(parents=True, exist_ok=True)
    names = args.module or list(MODULES)
    if not args.report:
        if not (work / "src").exists():
            _copy(args.revision, work)
        cosmic_ray = _cosmic_ray(work)
        for name in names:
            run_module(name, work, cosmic_ray, args.mutants, args.seed)
    print(f"seed {args.seed}, work folder {work}")
    for name in names:
        print(report(name, work))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
