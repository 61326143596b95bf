"""Tension solves for batches of square structure matrices."""

import numpy as np


def solve_batched(matrix: np.ndarray, rhs: np.ndarray) -> np.ndarray:
    """Solve ``matrix @ x = rhs`` for stacks (..., n, n) and (..., n); NaN rows where the
    matrix is singular (instead of failing the whole batch)."""
    try:
        return np.linalg.solve(matrix, rhs[..., None])[..., 0]
    except np.linalg.LinAlgError:
        det_ok = np.isfinite(np.linalg.cond(matrix)) & (np.abs(np.linalg.det(matrix)) > 0)
        out = np.full(rhs.shape, np.nan)
        out[det_ok] = np.linalg.solve(matrix[det_ok], rhs[det_ok][..., None])[..., 0]
        return out
