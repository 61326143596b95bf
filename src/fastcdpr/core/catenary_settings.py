"""The settings of the two catenary-robot solvers (iteration method and AAS,
:mod:`fastcdpr.core.robots.catenary_solvers`) as one typed value."""

import math
from dataclasses import dataclass


@dataclass(frozen=True)
class CatenarySolverSettings:
    """Tolerances of the inverse catenary (``catenary_tol_m``, m) and of the iteration method
    (end-point errors ``iteration_tol_length_m``, m; force residuals ``iteration_tol_force_N``,
    N), the Newton step cap ``max_iter``, and the AAS's two unstrained-length factors
    ``length_factors`` (s_0 = f k). A study of the cables alone leaves the iteration
    tolerances and the factors out: they are NaN, and any use of them shows."""

    catenary_tol_m: float
    max_iter: int
    iteration_tol_length_m: float = math.nan
    iteration_tol_force_N: float = math.nan
    length_factors: tuple[float, float] = (math.nan, math.nan)

    @property
    def iteration_kwargs(self) -> dict:
        """Keyword arguments of ``solve_iteration``."""
        return {"tol_length": self.iteration_tol_length_m, "tol_force": self.iteration_tol_force_N,
                "max_iter": self.max_iter}

    @property
    def aas_kwargs(self) -> dict:
        """Keyword arguments of ``solve_aas``."""
        return {"length_factors": self.length_factors, "tol": self.catenary_tol_m, "max_iter": self.max_iter}
