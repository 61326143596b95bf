"""Global sensitivity of phi_Max (the ufm paper's Definition 2) over the whole Table I box:
first-order and total Sobol indices from Saltelli sampling.

Estimators (A. Saltelli et al., "Variance based sensitivity analysis of model output. Design
and estimator for the total sensitivity index", Comput. Phys. Commun. 181 (2010) 259-270,
Table 2): S_i = mean(f_B (f_ABi - f_A)) / V (their eq. (b)) and Jansen's
S_Ti = mean((f_A - f_ABi)^2) / (2 V) (their eq. (f)), with V the variance of f over A and B,
and A_B^(i) the matrix A with column i taken from B. N base samples cost N (d + 2) designs."""

from collections.abc import Mapping, Sequence

import numpy as np
import pandas as pd
from scipy.stats import qmc

from fastcdpr.core.progress_bar import progress
from fastcdpr.papers.ufm.mechanism import UFM
from fastcdpr.papers.ufm.settings import TiltSearch
from fastcdpr.papers.ufm.study import phi_Max_many, with_design

OUTPUTS = ("phi_Max_deg", "phi_Max_connected_deg")


def saltelli_designs(names: Sequence[str], bounds: Mapping[str, tuple[float, float]], base_log2: int, seed: int) -> pd.DataFrame:
    """The N (d + 2) designs of Saltelli sampling, N = 2**base_log2, from one scrambled Sobol
    sequence of dimension 2 d (seeded): blocks "A", "B", then "AB_<name>" per parameter, each
    of N rows (``sample`` 0..N-1) with the parameters in m, scaled to ``bounds`` (Table I)."""
    d = len(names)
    lower = np.array([bounds[n][0] for n in names], float)
    upper = np.array([bounds[n][1] for n in names], float)
    unit = qmc.Sobol(2 * d, scramble=True, rng=np.random.default_rng(seed)).random_base2(base_log2)
    a, b = lower + unit[:, :d] * (upper - lower), lower + unit[:, d:] * (upper - lower)
    blocks = {"A": a, "B": b} | {f"AB_{n}": np.where(np.arange(d) == i, b, a) for i, n in enumerate(names)}
    parts = [pd.DataFrame(x, columns=list(names)).assign(block=k, sample=np.arange(len(x))) for k, x in blocks.items()]
    out = pd.concat(parts, ignore_index=True)[["block", "sample", *names]]
    out["block"] = out["block"].astype("string")
    return out


def evaluate_designs(ufm: UFM, designs: pd.DataFrame, names: Sequence[str], search: TiltSearch, block: int = 32) -> pd.DataFrame:
    """``designs`` with phi_Max (deg, both readings) of ``ufm`` changed to each row's
    parameters, ``block`` designs per exact search (:func:`phi_Max_many`, the same numbers
    as one design at a time)."""
    ufms = [with_design(ufm, **{n: float(v) for n, v in zip(names, row)}) for row in designs[list(names)].to_numpy()]
    values = np.empty((len(ufms), 2))
    for start in progress(range(0, len(ufms), block), "Sobol designs", every=max(1, len(ufms) // block // 10)):
        values[start:start + block] = np.stack(phi_Max_many(ufms[start:start + block], search)[:2], axis=-1)
    return designs.assign(**dict(zip(OUTPUTS, values.T)))


def sobol_indices(f_a: np.ndarray, f_b: np.ndarray, f_ab: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """First-order and total indices (d,) from f(A), f(B) (N,) and f(A_B^(i)) (d, N)."""
    variance = np.var(np.concatenate([f_a, f_b]))
    first = np.mean(f_b * (f_ab - f_a), axis=-1) / variance
    total = 0.5 * np.mean((f_a - f_ab) ** 2, axis=-1) / variance
    return first, total


def sobol_table(evaluations: pd.DataFrame, names: Sequence[str], bootstrap: int, seed: int,
                outputs: tuple[str, ...] = OUTPUTS) -> pd.DataFrame:
    """One row per (output, parameter): S_i and S_Ti with 95 % bootstrap half-widths over the
    base samples (``bootstrap`` resamples, seeded), and the output's mean and variance (deg, deg^2 for phi_Max)."""
    rng = np.random.default_rng(seed)
    rows = []
    for output in outputs:
        f = evaluations.pivot(index="sample", columns="block", values=output)
        f_a, f_b = f["A"].to_numpy(), f["B"].to_numpy()
        f_ab = np.stack([f[f"AB_{n}"].to_numpy() for n in names])
        first, total = sobol_indices(f_a, f_b, f_ab)
        picks = rng.integers(0, len(f_a), size=(bootstrap, len(f_a)))
        boot = [sobol_indices(f_a[k], f_b[k], f_ab[:, k]) for k in picks]
        first_hw, total_hw = (1.96 * np.std([b[j] for b in boot], axis=0) for j in (0, 1))
        for i, n in enumerate(names):
            rows.append({"output": output, "parameter": n, "first_order": first[i], "first_order_95": first_hw[i],
                         "total": total[i], "total_95": total_hw[i], "samples": len(f_a),
                         "mean": float(np.mean(np.concatenate([f_a, f_b]))),
                         "variance": float(np.var(np.concatenate([f_a, f_b])))})
    out = pd.DataFrame(rows)
    for col in ("output", "parameter"):
        out[col] = out[col].astype("string")
    return out
