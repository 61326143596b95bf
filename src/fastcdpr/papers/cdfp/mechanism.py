"""The cable-driven fine-tuning platform (CDFP) of the cdfp paper (Duan et al., MMT 2024):
a six-cable suspended robot hung below the first-level cable platform (the "base").

Frames and model (section 2 and the Appendix):

* Orientation by ZYZ Euler angles (theta, phi, -theta) (direction angle theta, pitch phi).
  The base (first-level platform) is pitched by phi_sta(phi_z) of eq (1) and the end
  effector by the zenith angle phi_z, both about the same Y axis, so relative to the base
  the end effector is pitched by phi_end = phi_z - phi_sta.
* Everything is expressed in the tilted base frame B: outlet points B_i on the circle r1 in
  the base plane z = 0, the end-effector centre P at (0, 0, -distance), anchors A_i on the
  circle r2 of the end-effector plane. Gravity -m g e_z of the global frame is rotated into
  B; the centre of mass is at P (section 4.1), moments are about P.
* The state point is the wrench the cables must supply, -(gravity wrench), so
  q = [R_OB^T (0, 0, m g); 0] (eqs (12)-(17) as printed have garbled signs; this sign is
  the one under which the sec. 4.1 statistics come out).
* Six cables, six DOF: the AWS is a parallelotope (64 vertices, 12 facets).

Table A1 (the geometry) is missing from the paper; :func:`fit_geometry` fits it to the
statistics of section 4.1 within the Appendix constraints.

Paper: J. Duan, H. Liu, Z. Shao, R. Yao, Z. Zhang, S. Caro, "Anti-disturbance performance
analysis and the innovative design of the FAST fine-tuning platform", Mechanism and
Machine Theory 197 (2024) 105645, doi:10.1016/j.mechmachtheory.2024.105645.

Layout of the points (an inference, configurable): outlet points in three pairs centred at
azimuths 0, 120, 240 deg, phi1 apart within a pair; anchor points in three pairs centred at
``anchor_offset`` + 0/120/240 deg, phi2 apart; cable j joins outlet j to anchor
``pairing[j]`` (points numbered by increasing azimuth, the first of each pair at
-phi/2). The default pairing (5, 0, 1, 2, 3, 4) with anchor_offset 60 deg is the
Gough-Stewart-like layout (each cable runs from a base pair to the nearer point of the
neighbouring anchor pair); it has D3 symmetry.

Also the planar 3-cable suspended robot of Figs. 5-7 (:class:`PlanarCSPR`). SI units, angles
in rad unless a name says ``_deg``.
"""

from dataclasses import dataclass, field, replace
from typing import NamedTuple, Sequence

import numpy as np

from fastcdpr.core.balance import solve_batched
from fastcdpr.core.cables.straight import planar_structure_matrix
from fastcdpr.core.robots.load import robot_from_dict
from fastcdpr.core.robots.model import Poses, Robot, Statics, statics
from fastcdpr.core.rotations import euler_matrix
from fastcdpr.core.ties import first_minimum
from fastcdpr.core.wrench_sets import MarginIndices, margin_indices, square_margin_indices

# --------------------------------------------------------------------------- eq (1)


@dataclass(frozen=True)
class PitchSchedule:
    """Pitch split of eq (1) between the first-level platform and the CDFP (rad).

    phi_sta = ratio * phi_z for phi_z <= z_break; above, the quadratic that is continuous
    with it in value and slope at z_break and reaches phi_c at z_max. With ratio 3/8,
    z_break 35 deg, z_max 50 deg, phi_c 14 deg this is eq (1) with the coefficients
    corrected to (phi_c/225 - 1/12) z^2 + (-14 phi_c/45 + 149/24) z + (49 phi_c/9 - 1225/12)
    (degrees; the paper prints 149/14 and 14/9, which is discontinuous at 35 deg).
    """

    phi_c: float  # phi_sta at z_max, rad (14 deg)
    ratio: float  # slope of the linear part (3/8)
    z_break: float  # rad (35 deg)
    z_max: float  # rad (50 deg)

    def base_pitch(self, zenith: np.ndarray) -> np.ndarray:
        """phi_sta(phi_z), eq (1) corrected, rad; the quadratic is used for all phi_z > z_break."""
        z = np.asarray(zenith, dtype=float)
        k = (self.phi_c - self.ratio * self.z_max) / (self.z_max - self.z_break) ** 2
        quad = self.ratio * z + k * (z - self.z_break) ** 2
        return np.where(z <= self.z_break, self.ratio * z, quad)

    def end_pitch(self, zenith: np.ndarray) -> np.ndarray:
        """phi_end = phi_z - phi_sta, the pitch of the CDFP relative to the base, rad."""
        return np.asarray(zenith, dtype=float) - self.base_pitch(zenith)


def eq1_printed_deg(zenith_deg: np.ndarray, phi_c_deg: float = 14.0) -> np.ndarray:
    """Eq (1) exactly as printed (degrees), kept only to document that it is garbled."""
    z = np.asarray(zenith_deg, dtype=float)
    c = phi_c_deg
    quad = (c / 225 - 1 / 12) * z**2 + (-14 * c / 45 + 149 / 14) * z + (14 * c / 9 - 1225 / 12)
    return np.where(z <= 35.0, 3 / 8 * z, quad)


# --------------------------------------------------------------------------- geometry


@dataclass(frozen=True)
class CDFPGeometry:
    """Table A1 parameters (missing from the paper; fitted). Lengths in m, angles in rad."""

    r1: float  # radius of the outlet-point circle on the base (< 3.3 m)
    r2: float  # radius of the anchor-point circle on the end effector (< 2.6 m)
    distance: float  # base plane to end-effector plane (about 2 m)
    phi1: float  # angle between the two outlet points of a pair
    phi2: float  # angle between the two anchor points of a pair
    anchor_offset: float = np.pi / 3  # azimuth of the first anchor pair's centre
    pairing: tuple[int, ...] = (5, 0, 1, 2, 3, 4)  # cable j: outlet j -> anchor pairing[j]

    def outlet_azimuths(self) -> np.ndarray:
        k = np.arange(6)
        return 2 * np.pi / 3 * (k // 2) + np.where(k % 2 == 0, -0.5, 0.5) * self.phi1

    def anchor_azimuths(self) -> np.ndarray:
        k = np.arange(6)
        return self.anchor_offset + 2 * np.pi / 3 * (k // 2) + np.where(k % 2 == 0, -0.5, 0.5) * self.phi2

    def outlets(self) -> np.ndarray:
        """B_i in the base frame, (6, 3), m."""
        a = self.outlet_azimuths()
        return np.stack([self.r1 * np.cos(a), self.r1 * np.sin(a), np.zeros(6)], axis=-1)

    def anchors(self) -> np.ndarray:
        """A_i in the end-effector frame, (6, 3), ordered by cable (pairing applied), m."""
        a = self.anchor_azimuths()[list(self.pairing)]
        return np.stack([self.r2 * np.cos(a), self.r2 * np.sin(a), np.zeros(6)], axis=-1)

    def min_spacing(self) -> tuple[float, float]:
        """Smallest distance between adjacent outlet points and between adjacent anchor points
        (Appendix constraint (5): > 0.3 m), m."""

        def gap(r, az):
            az = np.sort(np.mod(az, 2 * np.pi))
            d = np.diff(np.concatenate([az, az[:1] + 2 * np.pi]))
            return float(2 * r * np.sin(np.min(d) / 2))

        return gap(self.r1, self.outlet_azimuths()), gap(self.r2, self.anchor_azimuths())


@dataclass(frozen=True)
class CDFP:
    """A CDFP design with its load, tension bounds and pitch schedule (SI units)."""

    geometry: CDFPGeometry
    mass_kg: float  # end effector with receivers, 4300 kg
    gravity: float  # m/s^2 (9.8: 4300 kg x 9.8 = 42.14 kN = "1 mg")
    tension_min_N: float  # 1 kN
    tension_max_N: float  # 42.14 kN
    schedule: PitchSchedule

    @property
    def weight_N(self) -> float:
        return self.mass_kg * self.gravity

    @property
    def moment_unit_Nm(self) -> float:
        """m g r with r the anchor-circle radius r2 (section 4.1), N m."""
        return self.weight_N * self.geometry.r2

    @classmethod
    def from_config(cls, section: dict) -> "CDFP":
        """From a ``cdfp`` config section (see the proposed YAML): angles in degrees there."""
        g = section["geometry"]
        geom = CDFPGeometry(
            r1=float(g["r1_m"]),
            r2=float(g["r2_m"]),
            distance=float(g["distance_m"]),
            phi1=float(np.deg2rad(float(g["phi1_deg"]))),
            phi2=float(np.deg2rad(float(g["phi2_deg"]))),
            anchor_offset=float(np.deg2rad(float(g["anchor_offset_deg"]))),
            pairing=tuple(int(i) for i in g["pairing"]),
        )
        s = section["pitch_schedule"]
        sched = PitchSchedule(
            phi_c=float(np.deg2rad(float(s["phi_c_deg"]))),
            ratio=float(s["ratio"]),
            z_break=float(np.deg2rad(float(s["z_break_deg"]))),
            z_max=float(np.deg2rad(float(s["z_max_deg"]))),
        )
        m = section["model"]
        return cls(
            geometry=geom,
            mass_kg=float(m["mass_kg"]),
            gravity=float(m["gravity"]),
            tension_min_N=float(m["tension_min_N"]),
            tension_max_N=float(m["tension_max_N"]),
            schedule=sched,
        )


def pitch_rotations(schedule: PitchSchedule, theta: np.ndarray, zenith: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(R_OB, R_BP): base orientation ZYZ(theta, phi_sta, -theta) in the global frame and
    end-effector orientation ZYZ(theta, phi_end, -theta) in the base frame, (..., 3, 3)."""
    theta, zenith = np.broadcast_arrays(np.asarray(theta, float), np.asarray(zenith, float))
    r_ob = euler_matrix("ZYZ", np.stack([theta, schedule.base_pitch(zenith), -theta], axis=-1))
    r_bp = euler_matrix("ZYZ", np.stack([theta, schedule.end_pitch(zenith), -theta], axis=-1))
    return r_ob, r_bp


def cdfp_robot_data(cdfp: CDFP, branches=None, name: str = "cdfp") -> dict:
    """Robot-file data of a CDFP design in its base frame (cable i from B_i to A_i, the end
    effector centre P as platform origin, centre of mass at P), with the force-controlled
    ``branches`` (an :class:`fastcdpr.papers.cdfp.branches.UPSBranches` or None) as auxiliary branches."""
    geo = cdfp.geometry
    points = lambda prefix, rows: {f"{prefix}{i + 1}": [float(v) for v in r] for i, r in enumerate(rows)}  # noqa: E731
    joints = ([], []) if branches is None else (branches.base_joints, branches.ee_joints)
    data = {
        "name": name,
        "description": "CDFP (cdfp paper, Appendix eqs (A1)-(A3)) in its base frame, end effector centre P as platform origin",
        "gravity_m_per_s2": cdfp.gravity,
        "pose": {"orientation": "zyz"},
        "frame_points_m": {**points("B", geo.outlets()), **points("C0_", joints[0])},
        "platform_points_m": {**points("A", geo.anchors()), **points("C_", joints[1])},
        "platform": {"mass_kg": cdfp.mass_kg, "centre_of_mass_m": [0.0, 0.0, 0.0]},
        "cable_defaults": {"model": "straight", "tension_min_N": cdfp.tension_min_N, "tension_max_N": cdfp.tension_max_N},
        "cables": [{"name": f"cable {i + 1}", "frame_point": f"B{i + 1}", "platform_point": f"A{i + 1}"} for i in range(6)],
    }
    if joints[0]:
        data["auxiliary_branches"] = [
            {"name": f"UPS branch {i + 1}", "frame_point": f"C0_{i + 1}", "platform_point": f"C_{i + 1}",
             "force_min_N": float(branches.force_min_N), "force_max_N": float(branches.force_max_N)}
            for i in range(len(joints[0]))
        ]  # fmt: skip
    return data


def cdfp_model(cdfp: CDFP, branches=None) -> Robot:
    """The :class:`~fastcdpr.core.robots.model.Robot` of :func:`cdfp_robot_data`."""
    return robot_from_dict(cdfp_robot_data(cdfp, branches))


def cdfp_poses(cdfp: CDFP, theta, zenith, offset=None) -> Poses:
    """CDFP poses at direction angle ``theta`` and zenith angle (rad, broadcast): P at
    (0, 0, -distance) (+ ``offset`` (..., 3), m, e.g. the 100 mm compensation) in the base
    frame with attitude R_BP, the base pitched by R_OB (eq (1))."""
    return rotated_poses(cdfp, *pitch_rotations(cdfp.schedule, theta, zenith), offset)


def rotated_poses(cdfp: CDFP, r_ob: np.ndarray, r_bp: np.ndarray, offset=None) -> Poses:
    """:func:`cdfp_poses` from the :func:`pitch_rotations` (R_OB, R_BP) of its poses, which depend
    on the pitch schedule only: a fit computes them once for all its geometries."""
    position = np.zeros(r_bp.shape[:-2] + (3,))
    position[..., 2] = -cdfp.geometry.distance
    if offset is not None:
        position = position + np.asarray(offset, dtype=float)
    return Poses(position, r_bp, r_ob)


def cdfp_statics(cdfp: CDFP, theta, zenith, offset=None, extra_wrench=None) -> Statics:
    """:func:`fastcdpr.core.robots.model.statics` of the CDFP robot at :func:`cdfp_poses`: the
    structure matrix (..., 6, 6) of eqs (A1)-(A3) and the state point (..., 6), the wrench
    the cables must supply, [R_OB^T (0, 0, m g); 0], minus ``extra_wrench`` (any other wrench
    on the end effector, e.g. auxiliary branches or wind, base frame, about P; N, N m)."""
    st = statics(cdfp_model(cdfp), cdfp_poses(cdfp, theta, zenith, offset))
    return st if extra_wrench is None else st._replace(q=st.q - np.asarray(extra_wrench, dtype=float))


class CDFPMap(NamedTuple):
    """FMI/MMI over a (theta, zenith) grid, each (len(theta), len(zenith))."""

    fmi_mg: np.ndarray  # FMI / (m g)
    mmi_mgr: np.ndarray  # MMI / (m g r2)
    fmi_N: np.ndarray
    mmi_Nm: np.ndarray
    feasible: np.ndarray
    margin: np.ndarray  # signed membership margin of eq (8) (unit-normal wrench distance)
    tensions_N: np.ndarray  # (..., 6) the unique tensions A^-1 q (NaN where singular)
    singular: np.ndarray


def cdfp_index_map(cdfp: CDFP, theta: np.ndarray, zenith: np.ndarray) -> CDFPMap:
    """FMI/MMI (normalised and in SI), feasibility and cable tensions over the grid
    theta x zenith (1-D arrays, rad), by method II (Fig. 9):
    :func:`fastcdpr.core.wrench_sets.square_margin_indices` (as :func:`fastcdpr.core.api.margins`,
    and the unique tensions A^-1 q from its inverse, NaN where singular) of :func:`grid_statics`.
    Equal to :func:`cdfp_statics` with ``margin_indices`` and a solve to round-off (tested)."""
    A, q = grid_statics(cdfp, theta, zenith)
    ind, t = square_margin_indices(A, q, cdfp.tension_min_N, cdfp.tension_max_N, n_force=3)
    return CDFPMap(ind.fmi / cdfp.weight_N, ind.mmi / cdfp.moment_unit_Nm, ind.fmi, ind.mmi, ind.feasible, ind.margin,
                   t, ind.singular)  # fmt: skip


def grid_statics(cdfp: CDFP, theta: np.ndarray, zenith: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The structure matrix (len(theta), len(zenith), 6, 6) of eqs (A1)-(A3) and the state
    point (..., 6) of :func:`cdfp_statics` over the grid theta x zenith (1-D, rad), written out:
    ZYZ(theta, phi, -theta) from the sine and cosine of each azimuth and of each pitch (eq (1)),
    computed once, and only its first two columns (the anchors lie in the end-effector plane).
    Equal to :func:`cdfp_statics` to round-off (tested)."""
    theta = np.asarray(theta, dtype=float)[:, None, None]
    zenith = np.asarray(zenith, dtype=float)[None, :, None]
    s, c = np.sin(theta), np.cos(theta)
    end, base = cdfp.schedule.end_pitch(zenith), cdfp.schedule.base_pitch(zenith)
    ce, se, cb, sb = np.cos(end), np.sin(end), np.cos(base), np.sin(base)
    geo = cdfp.geometry
    a, b = geo.anchors(), geo.outlets()
    omc = 1.0 - ce  # R_BP = c_e I + (1 - c_e) k k^T + s_e [k]x, k = (-sin theta, cos theta, 0)
    cross = -omc * (s * c)
    rx = (ce + omc * (s * s)) * a[:, 0] + cross * a[:, 1]  # R_BP a_i, (T, Z, 6)
    ry = cross * a[:, 0] + (ce + omc * (c * c)) * a[:, 1]
    rz = -se * (c * a[:, 0] + s * a[:, 1])
    ux, uy, uz = b[:, 0] - rx, b[:, 1] - ry, geo.distance - rz  # B_i - (P + R_BP a_i), P = (0, 0, -distance)
    length = np.sqrt(ux * ux + uy * uy + uz * uz)
    ux, uy, uz = ux / length, uy / length, uz / length
    A = np.empty(rx.shape[:2] + (6, 6))
    A[..., 0, :], A[..., 1, :], A[..., 2, :] = ux, uy, uz
    A[..., 3, :], A[..., 4, :], A[..., 5, :] = ry * uz - rz * uy, rz * ux - rx * uz, rx * uy - ry * ux
    q = np.zeros(rx.shape[:2] + (6,))  # R_OB^T (0, 0, m g): m g times the third row of R_OB
    w = cdfp.weight_N
    q[..., 0], q[..., 1], q[..., 2] = (-w * (c * sb))[..., 0], (-w * (s * sb))[..., 0], w * cb[..., 0]
    return A, q


def _index_map(cdfp: CDFP, robot: Robot, poses: Poses, tensions: bool = True) -> CDFPMap:
    """:func:`cdfp_index_map` at ``poses`` (``robot``: :func:`cdfp_model` of ``cdfp``);
    ``tensions`` False leaves them out (None)."""
    A, q = statics(robot, poses)[:2]
    ind = margin_indices(A, q, cdfp.tension_min_N, cdfp.tension_max_N, n_force=3)
    t = solve_batched(A, q, ind.singular) if tensions else None
    return CDFPMap(ind.fmi / cdfp.weight_N, ind.mmi / cdfp.moment_unit_Nm, ind.fmi, ind.mmi, ind.feasible, ind.margin,
                   t, ind.singular)  # fmt: skip


# --------------------------------------------------------------------------- section 4.1 statistics and the fit


@dataclass(frozen=True)
class CDFPTargets:
    """Section 4.1 / 5 values the geometry is fitted to (normalised units mg, mgr; N)."""

    fmi_max_mg: float  # 0.49
    mmi_max_mgr: float  # 0.42
    fmi_mean_50_mg: float  # 0.19
    fmi_min_50_mg: float  # 0.15
    fmi_std_50_mg: float  # 0.045
    mmi_mean_50_mgr: float  # 0.13
    mmi_min_50_mgr: float  # 0.10
    mmi_std_50_mgr: float  # 0.022
    min_tension_N: float  # 4100 at theta = weak_theta, zenith = z_max
    weak_theta: float  # rad, 30 deg: the weakest direction at the maximum zenith


def targets_from_config(section: dict) -> "CDFPTargets":
    """CDFPTargets from a ``cdfp.fit.targets`` config mapping (weak_theta given in degrees)."""
    vals = {k: float(section[k]) for k in STAT_NAMES}
    return CDFPTargets(**vals, weak_theta=float(np.deg2rad(float(section["weak_theta_deg"]))))


def bounds_from_config(section: dict) -> "GeometryBounds":
    """GeometryBounds from a ``cdfp.fit.bounds`` mapping: lengths ``*_m`` and angles ``*_deg``
    as [lower, upper] pairs, and ``min_spacing_m``."""

    def pair(key, deg=False):
        lo, hi = (float(v) for v in section[key])
        return (float(np.deg2rad(lo)), float(np.deg2rad(hi))) if deg else (lo, hi)

    return GeometryBounds(
        r1=pair("r1_m"),
        r2=pair("r2_m"),
        distance=pair("distance_m"),
        phi1=pair("phi1_deg", True),
        phi2=pair("phi2_deg", True),
        min_spacing_m=float(section["min_spacing_m"]),
    )


STAT_NAMES = (
    "fmi_max_mg",
    "mmi_max_mgr",
    "fmi_mean_50_mg",
    "fmi_min_50_mg",
    "fmi_std_50_mg",
    "mmi_mean_50_mgr",
    "mmi_min_50_mgr",
    "mmi_std_50_mgr",
    "min_tension_N",
)


def cdfp_statistics(
    cdfp: CDFP, theta: np.ndarray, zenith: np.ndarray, weak_theta: float, zenith_max: float
) -> dict:
    """Section 4.1 statistics of the method II map over ``theta`` x ``zenith`` (rad): maxima
    over the map; mean, min, population std over theta at ``zenith_max``; the minimum cable
    tension at (weak_theta, zenith_max); the theta of the smallest FMI at zenith_max, and
    ``weak_gap_mg`` = FMI(weak_theta, zenith_max) - min_theta FMI(theta, zenith_max) (0 when
    weak_theta is a weakest direction). ``all_feasible`` flags infeasible or singular poses."""
    return StatisticsGrid(cdfp.schedule, theta, zenith, weak_theta, zenith_max).statistics(cdfp)


class StatisticsGrid:
    """The poses of :func:`cdfp_statistics` (the ``theta`` x ``zenith`` map and the pose
    (weak_theta, zenith_max), rad) with their rotations under the pitch ``schedule``, which
    no geometry changes: a fit evaluates all its geometries on one grid."""

    def __init__(self, schedule: PitchSchedule, theta, zenith, weak_theta: float, zenith_max: float):
        self.schedule, self.theta, zenith = schedule, np.asarray(theta, float), np.asarray(zenith, float)
        self.iz = int(np.argmin(np.abs(zenith - zenith_max)))
        self.map = pitch_rotations(schedule, *np.meshgrid(self.theta, zenith, indexing="ij"))
        self.weak = pitch_rotations(schedule, *np.meshgrid([float(weak_theta)], [float(zenith_max)], indexing="ij"))

    def statistics(self, cdfp: CDFP) -> dict:
        """:func:`cdfp_statistics` of ``cdfp`` (whose pitch schedule is the grid's)."""
        if cdfp.schedule != self.schedule:
            raise ValueError("the CDFP's pitch schedule is not the one the grid's rotations were computed for")
        robot = cdfp_model(cdfp)
        mp = _index_map(cdfp, robot, rotated_poses(cdfp, *self.map), tensions=False)
        f50, m50 = mp.fmi_mg[:, self.iz], mp.mmi_mgr[:, self.iz]
        weak = _index_map(cdfp, robot, rotated_poses(cdfp, *self.weak))
        t_weak, f_weak = weak.tensions_N[0, 0], weak.fmi_mg[0, 0]
        return {
            "fmi_max_mg": float(np.max(mp.fmi_mg)),
            "mmi_max_mgr": float(np.max(mp.mmi_mgr)),
            "fmi_mean_50_mg": float(np.mean(f50)),
            "fmi_min_50_mg": float(np.min(f50)),
            "fmi_std_50_mg": float(np.std(f50)),
            "mmi_mean_50_mgr": float(np.mean(m50)),
            "mmi_min_50_mgr": float(np.min(m50)),
            "mmi_std_50_mgr": float(np.std(m50)),
            "min_tension_N": float(np.min(t_weak)),
            "weakest_theta": float(self.theta[first_minimum(f50)]),
            "weak_gap_mg": float(f_weak - np.min(f50)),
            "all_feasible": bool(np.all(mp.feasible)),
        }


@dataclass(frozen=True)
class GeometryBounds:
    """Fit box and Appendix constraints (m, rad)."""

    r1: tuple[float, float]  # (lower, 3.3)
    r2: tuple[float, float]  # (lower, 2.6)
    distance: tuple[float, float]  # around 2 m
    phi1: tuple[float, float]
    phi2: tuple[float, float]
    min_spacing_m: float  # 0.3


class FitResult(NamedTuple):
    geometry: CDFPGeometry
    statistics: dict  # model values on the fit grid
    residuals: dict  # relative residuals (model - paper) / paper, and the weak-direction term
    cost: float  # 0.5 sum of squared residuals
    nfev: int  # map evaluations, finite-difference Jacobians included
    candidates: list  # (cost, geometry) of every start, best first


def _residuals(stats: dict, targets: CDFPTargets, geom: CDFPGeometry, bounds: GeometryBounds) -> dict:
    res = {k: (stats[k] - getattr(targets, k)) / getattr(targets, k) for k in STAT_NAMES}
    res["weak_direction"] = stats["weak_gap_mg"] / targets.fmi_min_50_mg
    s1, s2 = geom.min_spacing()
    res["spacing_penalty"] = 10.0 * (max(0.0, bounds.min_spacing_m - s1) + max(0.0, bounds.min_spacing_m - s2))
    res["feasibility_penalty"] = 0.0 if stats["all_feasible"] else 1.0
    return res


def fit_geometry(
    base: CDFP,
    targets: CDFPTargets,
    bounds: GeometryBounds,
    layouts: Sequence[tuple[float, tuple[int, ...]]],
    starts: Sequence[Sequence[float]],
    theta: np.ndarray,
    zenith: np.ndarray,
    zenith_max: float,
    max_nfev: int = 60,
) -> FitResult:
    """Least-squares fit of (r1, r2, distance, phi1, phi2) to the section 4.1 statistics.

    Residuals: (model - paper) / paper for each of :data:`STAT_NAMES`, the weak-direction
    term weak_gap / fmi_min_50 (0 when targets.weak_theta is a weakest direction), and
    penalties for the Appendix spacing constraint and for infeasible poses. For each layout
    ``(anchor_offset, pairing)`` and each start ``(r1, r2, distance, phi1, phi2)`` one bounded
    ``scipy.optimize.least_squares`` run, stopped after ``max_nfev`` residual evaluations
    (finite-difference Jacobians cost one more map per free parameter each). One evaluation
    is one method II map over ``theta`` x ``zenith`` (rad; must contain zenith_max).

    The statistics (mg, mgr with r = r2, N) are invariant under a uniform scaling of the
    geometry, so only the shape is determined: hold a length fixed (equal lower and upper
    bounds, e.g. r2 = 2.6 m, implied by the kN m values of section 4.1) or let the Appendix
    bounds set the scale. Returns the best geometry, its statistics and residuals.
    """
    from scipy.optimize import least_squares

    names = ("r1", "r2", "distance", "phi1", "phi2")
    lo_all = np.array([getattr(bounds, k)[0] for k in names], dtype=float)
    hi_all = np.array([getattr(bounds, k)[1] for k in names], dtype=float)
    free = hi_all > lo_all  # a parameter with equal bounds is held fixed
    lo, hi = lo_all[free], hi_all[free]

    def make(x, layout):
        full = lo_all.copy()
        full[free] = x
        lengths_angles = dict(zip(names, map(float, full)))
        return replace(base.geometry, **lengths_angles, anchor_offset=float(layout[0]), pairing=tuple(layout[1]))

    grid = StatisticsGrid(base.schedule, theta, zenith, targets.weak_theta, zenith_max)
    evaluated = {}  # geometry -> (statistics, residuals): the best geometry was evaluated in its run

    def evaluate(geom):
        if geom not in evaluated:
            stats = grid.statistics(replace(base, geometry=geom))
            evaluated[geom] = stats, _residuals(stats, targets, geom, bounds)
        return evaluated[geom]

    candidates, count = [], [0]
    for layout in layouts:
        for x0 in starts:
            x0 = np.clip(np.asarray(x0, float)[free], lo, hi)

            def fun(x, layout=layout):
                count[0] += 1
                _, r = evaluate(make(x, layout))
                return np.array(list(r.values()))

            sol = least_squares(fun, x0, bounds=(lo, hi), max_nfev=max_nfev, diff_step=1e-3, x_scale=hi - lo)
            candidates.append((float(sol.cost), make(sol.x, layout)))
    total = count[0]
    candidates.sort(key=lambda c: c[0])
    best = candidates[0][1]
    stats, res = evaluate(best)
    return FitResult(best, stats, res, candidates[0][0], total, candidates)


# --------------------------------------------------------------------------- planar example (Figs. 5-7)


@dataclass(frozen=True)
class PlanarCSPR:
    """Planar 3-cable suspended robot of Figs. 5-7 in the x-z plane (gravity along -z).

    ``outlets`` (3, 2) B_i on the frame and ``anchors`` (3, 2) A_i on the end effector
    (platform frame), (x, z) in m; ``dof`` 3 (F_x, F_z, M_y) or 2 (point mass: F_x, F_z).
    The paper gives no dimensions: the geometry is the caller's choice.
    """

    outlets: tuple[tuple[float, float], ...]
    anchors: tuple[tuple[float, float], ...]
    weight_N: float
    tension_min_N: float
    tension_max_N: float
    dof: int = 3
    com_offset: tuple[float, float] = field(default=(0.0, 0.0))  # p_g: centre of mass from P, platform frame, m

    def structure_matrix(self, position=(0.0, 0.0), angle=0.0) -> np.ndarray:
        """(..., dof, 3) at platform centre ``position`` (..., 2) and rotation ``angle`` about y."""
        return planar_structure_matrix(np.array(self.outlets), np.array(self.anchors), position, angle, self.dof)

    def state_point(self, angle=0.0) -> np.ndarray:
        """The wrench the cables must supply: (0, W) and, for dof 3, the moment -(p_g x G)_y
        = -(z_g G_x - x_g G_z) with G = (0, -W) (section 3.1, Fig. 5)."""
        angle = np.asarray(angle, float)
        c, s = np.cos(angle), np.sin(angle)
        xg = c * self.com_offset[0] + s * self.com_offset[1]
        f = np.stack(np.broadcast_arrays(np.zeros_like(angle), np.full_like(angle, self.weight_N)), axis=-1)
        if self.dof == 2:
            return f
        my = -(xg * self.weight_N)  # -(z_g G_x - x_g G_z) = -x_g W
        return np.concatenate([f, np.asarray(my)[..., None]], axis=-1)

    def indices(self, position=(0.0, 0.0), angle=0.0) -> MarginIndices:
        """FMI / MMI by method II (force coordinates F_x, F_z)."""
        A = self.structure_matrix(position, angle)
        return margin_indices(A, self.state_point(angle), self.tension_min_N, self.tension_max_N, n_force=2)


def grid_rad(step_deg: float, stop_deg: float, endpoint: bool) -> np.ndarray:
    """Helper for degree grids: 0, step, ... (< stop or <= stop), in rad."""
    n = int(round(stop_deg / step_deg)) + (1 if endpoint else 0)
    return np.deg2rad(np.arange(n) * step_deg)


__all__ = [
    "PitchSchedule",
    "eq1_printed_deg",
    "CDFPGeometry",
    "CDFP",
    "pitch_rotations",
    "cdfp_robot_data",
    "cdfp_model",
    "cdfp_poses",
    "cdfp_statics",
    "cdfp_index_map",
    "grid_statics",
    "CDFPMap",
    "CDFPTargets",
    "cdfp_statistics",
    "StatisticsGrid",
    "rotated_poses",
    "GeometryBounds",
    "FitResult",
    "fit_geometry",
    "targets_from_config",
    "bounds_from_config",
    "STAT_NAMES",
    "PlanarCSPR",
    "grid_rad",
]
