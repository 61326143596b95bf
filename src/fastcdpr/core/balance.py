"""Tension solves for batches of square structure matrices."""

import numpy as np

try:  # numpy's solve gufunc itself (LAPACK gesv per matrix): np.linalg.solve calls it after checks
    from numpy.linalg._umath_linalg import solve as _gesv  # that cost ~8 us a call on these batches
except ImportError:  # a numpy without the private module: _solve_public, the same numbers
    _gesv = None


def solve_batched(matrix: np.ndarray, rhs: np.ndarray, singular: np.ndarray | None = None) -> np.ndarray:
    """The library's one batched square solve: ``x`` (..., n) with ``matrix @ x = rhs`` for
    stacks (..., n, n) and (..., n) (float), e.g. the tensions t = A^-1 q of six cables (N).
    NaN rows where the matrix is singular (instead of failing the whole batch), and where
    ``singular`` (..., bool; None: none) flags a pose the caller's own test calls singular."""
    if _gesv is None or matrix.dtype != np.float64 or rhs.dtype != np.float64:
        x = _solve_public(matrix, rhs)
    else:
        with np.errstate(invalid="ignore"):  # gesv's output of a singular matrix is NaN
            x = _gesv(matrix, rhs[..., None], signature="dd->d")[..., 0]
    return x if singular is None else np.where(singular[..., None], np.nan, x)


def _solve_public(matrix: np.ndarray, rhs: np.ndarray) -> np.ndarray:
    """:func:`solve_batched` through ``np.linalg.solve`` (the fallback, and its test's
    reference): NaN rows where LU finds a zero pivot (``slogdet``'s sign 0), as gesv does."""
    try:
        return np.linalg.solve(matrix, rhs[..., None])[..., 0]
    except np.linalg.LinAlgError:
        regular = np.linalg.slogdet(matrix)[0] != 0
        out = np.full(rhs.shape, np.nan, dtype=np.result_type(matrix, rhs))
        out[regular] = np.linalg.solve(matrix[regular], rhs[regular][..., None])[..., 0]
        return out


def last_axis_max(a: np.ndarray, pairwise=np.maximum) -> np.ndarray:
    """``a.max(axis=-1)`` (NaN propagates) as a chain of elementwise maxima (``pairwise=
    np.minimum``: the minimum): numpy reduces a short last axis row by row, several times
    slower on the (poses, 6) arrays of a solve."""
    out = a[..., 0].copy()
    for k in range(1, a.shape[-1]):
        pairwise(out, a[..., k], out=out)
    return out


BALANCE_TOL = 1e-9  # |A t - q| allowed, relative to the round-off scale of A t - q
FEASIBILITY_TOL = 1e-9  # how far out of its bound a tension still counts as in it, relative to that bound
# plus the pose's largest tension (the round-off of a solution scales with its own tensions, not
# with a bound that is not reached: a huge or infinite t_max behaves as no bound)


def balances(A, t, q) -> np.ndarray:
    """True (...) where ``A t = q`` holds to round-off: max_i |A t - q|_i <= :data:`BALANCE_TOL`
    max_i (sum_j |A_ij| |t_j| + |q_i|), the pose's own wrench scale (the load and the
    tensions found, whatever the bounds). False for NaN or infinite tensions, e.g. at singular
    poses whose ``q`` is not in the range of ``A`` (a NaN residual compares False)."""
    residual = np.einsum("...ij,...j->...i", A, t) - q
    residual = last_axis_max(np.abs(residual, out=residual))
    scale = last_axis_max(np.einsum("...ij,...j->...i", np.abs(A), np.abs(t)) + np.abs(q))
    return residual <= BALANCE_TOL * scale


def bound_tolerances(t, t_min, t_max) -> tuple[np.ndarray, np.ndarray]:
    """Tolerances (..., m) N of the lower and upper tension bounds: :data:`FEASIBILITY_TOL`
    times the bound's size (0 if infinite) plus the pose's largest finite |t| (``t`` (..., m))."""
    size = lambda a: np.where(np.isfinite(a), np.abs(a), 0.0)  # noqa: E731 (an infinite bound: no tolerance needed)
    scale = last_axis_max(size(t))[..., None]
    return FEASIBILITY_TOL * (size(t_min) + scale), FEASIBILITY_TOL * (size(t_max) + scale)


def within_bounds(t, t_min, t_max) -> np.ndarray:
    """True (...) where every tension (..., m) is inside its bounds to
    :func:`bound_tolerances` (False for NaN)."""
    tol_lo, tol_hi = bound_tolerances(t, t_min, t_max)
    return np.all((t >= t_min - tol_lo) & (t <= t_max + tol_hi), axis=-1)
