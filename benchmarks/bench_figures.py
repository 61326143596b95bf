"""Cost of the figure jobs: one Python process per figure (as one rule per figure ran them)
against one process per figure rule (workflow/rules/figures.smk), on the baseline tables (not a test).

    .venv/bin/python benchmarks/bench_figures.py [rounds]

Each process imports what a figure job imports and makes its figures with
fastcdpr.workflow.figures.make, as workflow/scripts/figures.py does; the CPU time (user +
system) of the finished processes is summed, old and new interleaved, best of ``rounds``
(default 3). The figures are byte-identical either way (the second half checks it).
"""

import resource
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from common import config  # noqa: E402

from fastcdpr.workflow.figures import SECTIONS, section  # noqa: E402
from tests.regression import BASELINE  # noqa: E402

CODE = """
import sys
sys.path.insert(0, {root!r})
from fastcdpr.workflow.figures import make
from tests.test_plotting import baseline_file
for name in sys.argv[1:]:
    make(name, {out!r} + "/" + name + ".png", baseline_file)
"""


def children_cpu() -> float:
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def run(groups: list[list[str]], out: Path) -> float:
    """CPU seconds of one process per group."""
    start = children_cpu()
    for names in groups:
        subprocess.run([sys.executable, "-c", CODE.format(root=str(ROOT), out=str(out)), *names], check=True)
    return children_cpu() - start


def main() -> None:
    rounds = int(sys.argv[1]) if len(sys.argv) > 1 else 3
    made = {p.stem for p in (BASELINE / "figures").glob("*.png")}
    cfg = config()
    values = {"phi": [f"{phi:g}" for phi in cfg["ufm"]["disturbance"]["tilts_deg"]], "robot": list(cfg["robots"])}
    rules = [[n for n in section(rule, **values) if n in made] for rule in SECTIONS]
    figures = [[name] for names in rules for name in names]
    with tempfile.TemporaryDirectory() as a, tempfile.TemporaryDirectory() as b:
        old, new = [], []
        for _ in range(rounds):
            old.append(run(figures, Path(a)))
            new.append(run(rules, Path(b)))
        same = all((Path(a) / f"{n}.png").read_bytes() == (Path(b) / f"{n}.png").read_bytes() for [n] in figures)
    print(f"{len(figures)} figures: {len(figures)} processes {min(old):.1f} CPU s, {len(rules)} processes "
          f"(one per figure rule) {min(new):.1f} CPU s: {min(old) / min(new):.2f}x less; byte-identical: {same}")


if __name__ == "__main__":
    main()
