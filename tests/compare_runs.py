"""The margins of two runs: per table and float column, the largest absolute and relative
difference between two results folders beside the column's stated tolerance
(fastcdpr.workflow.tolerances), and the worst ratio of difference to tolerance (above 1: beyond it).

    .venv/bin/python tests/compare_runs.py RESULTS_A RESULTS_B [--all]

RESULTS_B is the reference (tests/baseline, or the first of two numeric paths). Only columns
that differ are listed unless --all; uncertainty reruns are summed into their table's rows.
``--runtime`` prints instead the numeric path this interpreter runs on: numpy's SIMD
extensions and each BLAS library's core type and thread count (threadpoolctl).
"""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from fastcdpr.core.io import read_parquet  # noqa: E402
from fastcdpr.workflow.tolerances import column_tolerances, table_key  # noqa: E402
from tests.regression import column_differences, result_files  # noqa: E402


def runtime() -> str:
    """numpy's SIMD extensions found and not found, and each BLAS library's architecture
    (OpenBLAS core type) and threads: what the numeric path is."""
    import numpy as np
    from numpy._core._multiarray_umath import __cpu_baseline__, __cpu_dispatch__, __cpu_features__
    import scipy.linalg  # noqa: F401  (loads scipy's own OpenBLAS)
    from threadpoolctl import threadpool_info

    found = [f for f in __cpu_dispatch__ if __cpu_features__.get(f)]
    lines = [f"numpy {np.__version__}: SIMD baseline {' '.join(__cpu_baseline__)}; dispatched {' '.join(found) or '-'}; "
             f"off {' '.join(f for f in __cpu_dispatch__ if not __cpu_features__.get(f)) or '-'}"]
    for lib in threadpool_info():
        lines.append(f"{lib['internal_api']} {lib.get('version')} ({Path(lib['filepath']).name}): "
                     f"core type {lib.get('architecture')}, {lib['num_threads']} threads")
    return "\n".join(lines)


def margins(a: Path, b: Path, show_all: bool = False) -> tuple[list[str], int]:
    """Rows of the margin table and the number of columns beyond their tolerance."""
    rows, beyond, worst = [], 0, {}
    common = sorted(set(result_files(a)[0]) & set(result_files(b)[0]))
    for rel in common:
        x, y = read_parquet(a / rel)[0], read_parquet(b / rel)[0]
        if list(x.columns) != list(y.columns) or len(x) != len(y):
            rows.append(f"| `{rel}` | (shape) | {x.shape} vs {y.shape} | | | | |")
            beyond += 1
            continue
        for col, (d, r, m, n, _) in column_differences(x, y, str(rel)).items():
            key = (table_key(rel), col)  # an uncertainty run's or robot's table with its original's
            old = worst.get(key, (0.0, 0.0, 0.0, 0, 0, str(rel)))
            worst[key] = (max(old[0], d), max(old[1], r), max(old[2], m), old[3] + n, old[4] + 1, old[5])
    for (table, col), (d, r, m, n, runs, rel) in worst.items():
        beyond += n > 0
        if show_all or d > 0:
            tols = column_tolerances(rel, col)
            stated = "; ".join(f"rtol {t.rtol:g}, atol {'scale' if t.atol is None else f'{t.atol:.2g}'}"
                               + (f" x {t.units[1]} / {t.units[0]}" if t.units else "")
                               + (f" ({t.rows[1]})" if t.rows else "") for t in tols)
            rows.append(f"| `{table}` | `{col}` | {d:.2e} | {r:.2e} | {stated} | {m:.2g} | {n} |")
    return rows, beyond


def main() -> None:
    if "--runtime" in sys.argv:
        print(runtime())
        return
    a, b = (Path(p) for p in sys.argv[1:3])
    rows, beyond = margins(a, b, "--all" in sys.argv)
    print(f"{a} against {b}: largest differences per column beside its tolerance\n")
    print("| table | column | max abs | max rel | tolerance | max diff / allowed | rows beyond |")
    print("|---|---|---|---|---|---|---|")
    print("\n".join(rows))
    print(f"\n{beyond} columns beyond their tolerance")
    sys.exit(1 if beyond else 0)


if __name__ == "__main__":
    main()
