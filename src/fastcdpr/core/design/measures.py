"""Measures of n decoded designs over a task, batched over designs x poses and computed through
the core's public analyses (:mod:`fastcdpr.core.api`, :mod:`fastcdpr.core.tilt_search`,
:mod:`fastcdpr.core.clearance`). A design file names each measure and gives its kind:

* ``feasible_fraction`` / ``feasible_volume``: the share of task poses in the wrench-feasible
  workspace (cdfp paper eq (8)), or their number times ``cell_volume_m3``;
* ``min_fmi`` / ``min_mmi``: the smallest force / moment margin index over the task (N, N m;
  cdfp paper eq (7), negative outside the workspace);
* ``tilt_capability``: the ufm paper's phi_Max (eq (15)) of any robot, deg: over the azimuths
  ``azimuth_deg``, the smallest of the largest tilts in (0, ``upper_deg``] at which every
  tension is within its bounds (six cables; more: the weight inside the available wrench
  set), by the exact scan-and-bisect search of :func:`fastcdpr.core.tilt_search.lowest_tilt_limits`
  on the generator's poses (or a zero-torsion tilt at ``position_m``);
* ``max_tension`` / ``tension_range``: the largest tension / largest minus smallest over the
  feasible task poses (N, :func:`fastcdpr.core.api.tensions`);
* ``min_stiffness``: the smallest eigenvalue (N/m) of the translational block of the
  stiffness (eq (22) of the ufm paper) with cables of axial stiffness ``ea_N``, over the
  feasible task poses;
* ``worst_disturbance``: the smallest disturbance force (N) that slackens a cable (ufm paper
  sec. IV.A, first order; moment ratio ``ratio_m``), over the feasible task poses;
* ``min_clearance``: the smallest cable-cable distance over the task (m);
* ``min_spacing``: the smallest distance between named points (all pairs, or neighbours in
  the list's ring order), m;
* ``suspension_margin``: the lowest of ``frame_points`` minus the highest platform point (m,
  base frame) at the tilt found by the ``tilt`` measure, over its azimuths (eq (16));
* ``linear``: a linear function of the parameters (``terms``: name -> coefficient, plus
  ``constant``), e.g. eq (16)'s r - r_p.

A broken design (two cables that coincide, fewer than six cables that can pull, a measure
that is not finite, every task pose infeasible) gets its reason in ``broken`` and 0 for every
value: never NaN."""

from dataclasses import replace

import numpy as np

from fastcdpr.core import api, elastic
from fastcdpr.core.clearance import interference
from fastcdpr.core.design.problem import Measured
from fastcdpr.core.design.task import angle_poses, spaced
from fastcdpr.core.robots.model import Robot, square_tensions
from fastcdpr.core.tilt_search import lowest_tilt_limits

TASK_KINDS = {"feasible_fraction", "feasible_volume", "min_fmi", "min_mmi", "max_tension", "tension_range",
              "min_stiffness", "worst_disturbance", "min_clearance"}
MIN_PULLING = 6
CHUNK = 4096  # poses per piece of the tilt search's solves: their temporaries stay in cache (as the ufm study's)
DESIGN_POSES = 2**18  # design x task poses measured at once: a batch above it is measured in pieces of designs


def rows_of(robot: Robot, rows: np.ndarray) -> Robot:
    """The robot of designs ``rows`` (k,) of a robot of batch shape (n, 1), batch shape (k,)."""
    def take(a, core: int):
        a = np.asarray(a)
        if a.ndim <= core:
            return a
        a = a[rows, 0]  # a copy: read-only without another
        a.flags.writeable = False
        return a

    groups = tuple(replace(g, **{f.name: take(getattr(g, f.name), 2 if f.metadata["vector"] else 1)
                                 for f in g.array_fields()}) for g in robot.cables)
    return replace(robot, frame_points=take(robot.frame_points, 2), platform_points=take(robot.platform_points, 2),
                   ea=take(robot.ea, 1), tension_min=take(robot.tension_min, 1), tension_max=take(robot.tension_max, 1),
                   mass=take(robot.mass, 0), cables=groups)


def tension_margins(robot: Robot, poses) -> np.ndarray:
    """Constraint margins (..., c) of poses, feasible where all are >= 0: six cables, the
    tensions' margins to their bounds (t - t_min, t_max - t; -inf where nothing balances, as
    the ufm paper's eq (14)); more cables, the weight's slack in the available wrench set."""
    if robot.m == 6:
        t = square_tensions(robot, poses)
        margins = np.concatenate([t - robot.tension_min, robot.tension_max - t], axis=-1)
        return np.where(np.isnan(margins), -np.inf, margins)
    return np.nan_to_num(api.workspace(robot, poses).margin, nan=-np.inf)[..., None]


class _Context:
    """What the measures of one batch share: the design, its task poses, and the analyses
    more than one measure asks for (computed once, on first use)."""

    def __init__(self, space, task, design, x):
        self.space, self.task, self.design, self.x = space, task, design, x
        self.n, self.robot, self.values, self._cache = len(x), design.robot, {}, {}

    def cached(self, key, compute):
        if key not in self._cache:
            self._cache[key] = compute()
        return self._cache[key]

    @property
    def poses(self):
        return self.cached("poses", lambda: self.task.poses(self.design))

    @property
    def margins(self):
        return self.cached("margins", lambda: api.margins(self.robot, self.poses))

    @property
    def tensions(self):
        return self.cached("tensions", lambda: api.tensions(self.robot, self.poses))

    @property
    def feasible(self) -> np.ndarray:
        """(n, P) feasible task poses: the tensions' where computed (the same poses, decided by
        the tension solve), else the margins'."""
        if "tensions" not in self._cache:
            return np.broadcast_to(self.margins.feasible, (self.n, self.task.size))
        return np.broadcast_to(self.tensions.feasible, (self.n, self.task.size))


def _over_feasible(ctx, values, reduce):
    """``reduce`` over the feasible task poses of values (n, P) (0 where none is)."""
    ok = ctx.feasible
    fill = -np.inf if reduce is np.max else np.inf
    out = reduce(np.where(ok, values, fill), axis=-1)
    return np.where(ok.any(axis=-1), out, 0.0)


def _tilt(ctx, spec):
    space, design = ctx.space, ctx.design
    azimuth = np.radians(spaced(spec["azimuth_deg"]))
    per, position = azimuth.size, spec.get("position_m", (0.0, 0.0, 0.0))

    def margins(r, phi):
        out = []
        for part in range(0, len(r), CHUNK):  # cache-sized pieces
            rk, g = r[part : part + CHUNK], r[part : part + CHUNK] // per
            rows = design._replace(robot=rows_of(design.robot, g), arguments={k: v[g, 0] for k, v in design.arguments.items()})
            out.append(tension_margins(rows.robot, angle_poses(space, rows, azimuth[rk % per], phi[part : part + CHUNK], position)))
        return np.concatenate(out) if out else np.zeros((0, 1))

    limits = lowest_tilt_limits(margins, (ctx.n, per), np.radians(spec["upper_deg"]), np.radians(spec["scan_step_deg"]),
                                np.radians(spec["tolerance_deg"]), connected=False)
    return np.degrees(limits.largest)


def _suspension(ctx, spec):
    tilt = ctx.space.data["measures"][spec["tilt"]]
    azimuth = np.radians(spaced(tilt["azimuth_deg"]))
    phi = np.radians(ctx.values[spec["tilt"]])
    poses = angle_poses(ctx.space, ctx.design, azimuth[None, :], phi[:, None], tilt.get("position_m", (0.0, 0.0, 0.0)))
    points = np.einsum("...ij,...kj->...ki", poses.rotation, ctx.robot.platform_points)  # (n, A, m, 3)
    highest = np.max(points[..., 2] + np.asarray(poses.position)[..., None, 2], axis=-1)
    lowest = np.min(ctx.space.named_points(ctx.robot, spec["frame_points"])[..., 2], axis=-1)
    return np.min(lowest - highest, axis=-1)


def _spacing(ctx, spec):
    p = ctx.space.named_points(ctx.robot, spec["points"]).reshape(ctx.n, -1, 3)
    if spec.get("neighbours", "all") == "ring":
        return np.min(np.linalg.norm(p - np.roll(p, -1, axis=1), axis=-1), axis=-1)
    i, j = np.triu_indices(p.shape[1], 1)
    return np.min(np.linalg.norm(p[:, i] - p[:, j], axis=-1), axis=-1)


def _stiffness(ctx, spec) -> elastic.Elastic:
    """The stiffness at the task poses with cables of axial stiffness ``ea_N`` at the cached
    tensions (as :func:`fastcdpr.core.api.stiffness` computes it)."""
    robot = replace(ctx.robot, ea=np.full(ctx.robot.m, float(spec["ea_N"])))
    return ctx.cached(("elastic", spec["ea_N"]), lambda: elastic.elastic_stiffness(robot, ctx.poses, ctx.tensions.tension))


def _smallest_stiffness(ctx, spec):
    k = _stiffness(ctx, spec).stiffness[..., :3, :3]
    finite = np.all(np.isfinite(k), axis=(-1, -2))  # not at poses without tensions
    k = np.where(finite[..., None, None], k, 0.0)
    eig = np.linalg.eigvalsh(0.5 * (k + np.swapaxes(k, -1, -2)))[..., 0]
    return _over_feasible(ctx, np.where(finite, eig, -np.inf), np.min)


def _disturbance(ctx, spec):
    worst = elastic.worst_disturbance(_stiffness(ctx, spec), spec.get("ratio_m", 0.0)).force_N
    return _over_feasible(ctx, np.nan_to_num(worst, nan=np.inf), np.min)


def _linear(ctx, spec):
    names = ctx.space.names
    return spec.get("constant", 0.0) + sum(c * ctx.x[:, names.index(p)] for p, c in spec["terms"].items())


def _max_tension(ctx, spec):
    return _over_feasible(ctx, np.max(np.nan_to_num(ctx.tensions.tension, nan=-np.inf), axis=-1), np.max)


def _tension_range(ctx, spec):
    t = ctx.tensions.tension  # NaN at infeasible poses, which _over_feasible leaves out
    return (_over_feasible(ctx, np.max(np.nan_to_num(t, nan=-np.inf), axis=-1), np.max)
            - _over_feasible(ctx, np.min(np.nan_to_num(t, nan=np.inf), axis=-1), np.min))


KINDS = {
    "feasible_fraction": lambda ctx, spec: np.mean(ctx.feasible, axis=-1),
    "feasible_volume": lambda ctx, spec: np.sum(ctx.feasible, axis=-1) * spec.get("cell_volume_m3", 1.0),
    "min_fmi": lambda ctx, spec: np.min(np.broadcast_to(ctx.margins.fmi, (ctx.n, ctx.task.size)), axis=-1),
    "min_mmi": lambda ctx, spec: np.min(np.broadcast_to(ctx.margins.mmi, (ctx.n, ctx.task.size)), axis=-1),
    "tilt_capability": _tilt,
    "max_tension": _max_tension,
    "tension_range": _tension_range,
    "min_stiffness": _smallest_stiffness,
    "worst_disturbance": _disturbance,
    "min_clearance": lambda ctx, spec: np.min(np.broadcast_to(
        interference(ctx.robot, ctx.poses).min_cable_cable, (ctx.n, ctx.task.size)), axis=-1),
    "min_spacing": _spacing,
    "suspension_margin": _suspension,
    "linear": _linear,
}


def _structural_reasons(robot: Robot, n: int) -> np.ndarray:
    """Why designs are broken before any pose: two cables that coincide (both ends), fewer
    than six cables that can pull (t_max > max(t_min, 0))."""
    reasons = np.full(n, "", dtype=object)
    t_lo = np.broadcast_to(robot.tension_min, (n, 1, robot.m))[:, 0]
    t_hi = np.broadcast_to(robot.tension_max, (n, 1, robot.m))[:, 0]
    pulling = np.sum(t_hi > np.maximum(t_lo, 0.0), axis=-1)
    reasons[pulling < MIN_PULLING] = [f"only {k} cables can pull (t_max > t_min), fewer than {MIN_PULLING}"
                                      for k in pulling[pulling < MIN_PULLING]]
    frame = np.broadcast_to(robot.frame_points, (n, 1, robot.m, 3))[:, 0]
    platform = np.broadcast_to(robot.platform_points, (n, 1, robot.m, 3))[:, 0]
    ends = np.concatenate([frame, platform], axis=-1)  # (n, m, 6)
    same = np.all(ends[:, :, None] == ends[:, None, :], axis=-1) & ~np.eye(robot.m, dtype=bool)
    for k in np.flatnonzero(same.any(axis=(1, 2)) & (reasons == "")):
        i, j = np.argwhere(same[k])[0]
        reasons[k] = f"cables {i + 1} and {j + 1} coincide (the same frame and platform points)"
    return reasons


def measure(space, task, x) -> Measured:
    """The measures of the design file of ``space`` (its ``measures`` section, in file order)
    of positions ``x`` (n, d) over ``task``, with the broken designs' reasons; in pieces of
    designs of at most :data:`DESIGN_POSES` design x task poses (no task: one pose; each design's measures are its
    own: the pieces give the values of one batch, in bounded memory: the CDFP's 360 x 51 task
    takes about 1.4 kB per design-pose)."""
    x = np.atleast_2d(np.asarray(x, dtype=float))
    per = max(1, DESIGN_POSES // max(task.size if task is not None else 1, 1))
    if len(x) <= per:
        return _measure(space, task, x)
    parts = [_measure(space, task, x[i : i + per]) for i in range(0, len(x), per)]
    return Measured({name: np.concatenate([p.values[name] for p in parts]) for name in parts[0].values},
                    np.concatenate([p.broken for p in parts]))


def _measure(space, task, x) -> Measured:
    """:func:`measure` of one piece of designs."""
    design = space.decode(x)
    ctx = _Context(space, task, design, x)
    broken = _structural_reasons(design.robot, len(x))
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        for name, spec in space.data["measures"].items():
            ctx.values[name] = np.asarray(KINDS[spec["kind"]](ctx, spec), dtype=float).reshape(len(x))
    bad = {name: ~np.isfinite(v) for name, v in ctx.values.items()}
    for name, b in bad.items():
        broken[b & (broken == "")] = f"{name} is not finite (coincident points or a singular pose)"
    if ctx._cache.keys() & {"margins", "tensions"}:
        none = ~ctx.feasible.any(axis=-1)
        broken[none & (broken == "")] = "no task pose is feasible"
    values = {name: np.where(broken == "", v, 0.0) for name, v in ctx.values.items()}
    return Measured(values, broken.astype(str))
