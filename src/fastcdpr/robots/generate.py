"""The three papers' mechanisms as robot files, and the poses at which the papers study them.

* :func:`ufm_robot`: the upgraded feed mechanism (ufm paper) in its star frame S: six
  pulley cables from B_i round the platform pulleys P_i to D_i (eqs (4)-(11)); its poses
  (:func:`ufm_poses`) put the platform at (0, 0, z_p) with attitude sRm and the star frame's
  tilt gRs as the base rotation (eqs (1)-(3)).
* :func:`six_tower_robot`: the six-tower FAST CDPR with catenary cables (aas paper,
  eqs (1)-(2)); tower tops and cabin anchors computed with the paper's value of pi.
* :func:`cdfp_robot`: the CDFP (cdfp paper) in its base frame, with the one-branch
  auxiliary strut of section 4.2; its poses (:func:`cdfp_poses`) are the end effector at
  (0, 0, -distance) with attitude R_BP and the base pitch R_OB as the base rotation.

Each takes the config section of its paper (the same keys the studies read) and returns
robot-file data; :func:`robot_yaml` writes it with a header saying it was generated.
"""

from dataclasses import replace
from functools import lru_cache
from typing import TYPE_CHECKING

import numpy as np
import yaml

from fastcdpr.mechanisms.cdfp import CDFP, cdfp_poses, cdfp_robot_data  # noqa: F401 (cdfp_poses: the CDFP's poses)
from fastcdpr.mechanisms.ufm import UFM, UFMDesign, anchors, pulley_offsets, star_and_platform
from fastcdpr.robots.load import robot_from_dict
from fastcdpr.robots.model import Poses, Robot, read_only

if TYPE_CHECKING:  # the six-tower mechanism builds its robot here
    from fastcdpr.mechanisms.six_tower import SixTowerCDPR

# The public FAST model's tension limits (CASPR's FAST model; the aas paper states none).
FAST_TENSION_BOUNDS_N = (120000.0, 1200000.0)


def _points(prefix: str, array) -> dict:
    return {f"{prefix}{i + 1}": [float(v) for v in row] for i, row in enumerate(np.asarray(array, dtype=float))}


def ufm_robot(model: dict, design: dict, name: str = "ufm") -> dict:
    """Robot data of a UFM design (``ufm.model`` and one ``ufm.designs`` entry of the config)."""
    ufm = UFM.from_config(model, design)
    b, d = anchors(ufm.design)
    cables = [
        {"name": f"cable {i + 1}", "frame_points": [f"B{i + 1}", f"D{i + 1}"], "platform_point": f"P{i + 1}"}
        for i in range(6)
    ]
    return {
        "name": name,
        "description": "UFM (ufm paper, eqs (4)-(11)) in its star frame S: cable i runs from B_i round the pulley P_i to D_i",
        "gravity_m_per_s2": ufm.gravity,
        "pose": {"orientation": "tilt_torsion"},
        "frame_points_m": {**_points("B", b), **_points("D", d)},
        "platform_points_m": _points("P", pulley_offsets(ufm.design)),
        "platform": {"mass_kg": ufm.mass_kg, "centre_of_mass_m": [0.0, 0.0, 0.0]},
        "cable_defaults": {
            "model": "pulley",
            "radius_m": ufm.design.r_u,
            "tension_min_N": ufm.tension_min_N,
            "tension_max_N": ufm.tension_max_N,
        },
        "cables": cables,
    }


def ufm_poses(design: dict, theta, phi) -> Poses:
    """UFM poses at azimuth ``theta`` and total tilt ``phi`` (rad, broadcast): the platform at
    (0, 0, z_p) in S with attitude sRm, the star frame tilted by gRs (eqs (1)-(3)). ``z_p``
    may be an array that broadcasts with the poses."""
    g_R_s, s_R_m = star_and_platform(theta, phi)
    z_p = np.asarray(design["z_p"], dtype=float)
    position = np.zeros(np.broadcast_shapes(s_R_m.shape[:-2], z_p.shape) + (3,))
    position[..., 2] = z_p
    return Poses(position, s_R_m, g_R_s)


@lru_cache(maxsize=256)
def _ufm_file_robot(ufm: UFM) -> Robot:
    """The loaded robot of :func:`ufm_robot`'s data for a UFM with scalar fields."""
    design = {n: float(getattr(ufm.design, n)) for n in UFMDesign.names()}
    model = {"mass_kg": ufm.mass_kg, "gravity": ufm.gravity, "tension_min_N": ufm.tension_min_N,
             "tension_max_N": ufm.tension_max_N}
    return robot_from_dict(ufm_robot(model, design))


@lru_cache(maxsize=16)
def _ufm_template(gravity: float, tension_min_N: float, tension_max_N: float) -> Robot:
    """A UFM robot whose points, radii and mass a batched robot replaces (any design: unit one)."""
    return _ufm_file_robot(UFM(UFMDesign(*[1.0] * len(UFMDesign.names())), 1.0, gravity, tension_min_N, tension_max_N))


def ufm_model(ufm: UFM) -> Robot:
    """The :class:`Robot` of a UFM, loaded from :func:`ufm_robot`'s data. The design's fields
    and the mass may be arrays that broadcast with the poses (one design per pose, e.g. a
    whole PSO swarm in one solve): the robot is then batched (:attr:`Robot.batch_shape`),
    its points from the same eqs (4)-(5) as the file's."""
    fields = [getattr(ufm.design, n) for n in UFMDesign.names()]
    if all(np.ndim(v) == 0 for v in (*fields, ufm.mass_kg)):
        return _ufm_file_robot(ufm)
    template = _ufm_template(ufm.gravity, ufm.tension_min_N, ufm.tension_max_N)
    b, d = anchors(ufm.design)
    p = pulley_offsets(ufm.design)
    for fresh in (b, d, p):  # new arrays: read-only without a copy (the inner loop of a design search)
        fresh.flags.writeable = False
    radius = np.broadcast_to(np.asarray(ufm.design.r_u, dtype=float)[..., None], b.shape[:-1])  # a read-only view
    pulleys = replace(template.cables[0], far_frame_points=d, radius=radius)
    return replace(template, frame_points=b, platform_points=p, cables=(pulleys,), mass=read_only(ufm.mass_kg))


def six_tower_robot(mech: "SixTowerCDPR", tension_bounds_N=FAST_TENSION_BOUNDS_N, name: str = "fast_six_tower") -> dict:
    """Robot data of the six-tower FAST CDPR (see :func:`fastcdpr.studies.aas.mechanism_from_config`):
    catenary cables from the tower tops B_i to the cabin anchors. The aas paper states no
    tension limits; ``tension_bounds_N`` defaults to the public FAST model's 120-1200 kN."""
    g = abs(mech.gravity)
    cables = [{"name": f"cable {i + 1}", "frame_point": f"B{i + 1}", "platform_point": f"A{i + 1}"} for i in range(6)]
    return {
        "name": name,
        "description": "six-tower FAST CDPR (aas paper, eqs (1)-(2)), catenary cables; points computed with pi = "
        f"{mech.pi_value}",
        "gravity_m_per_s2": g,
        "pose": {"orientation": "zyx"},
        "frame_points_m": _points("B", mech.tower_points),
        "platform_points_m": _points("A", mech.anchor_points),
        "platform": {
            "mass_kg": mech.mass,
            "centre_of_mass_m": [float(v) for v in mech.mass_centre],
            "centre_of_mass_frame": "platform" if mech.rotate_mass_centre else "base",
        },
        "cable_defaults": {
            "model": "catenary",
            "ea_N": mech.ea,
            "weight_per_length_N_per_m": mech.linear_density * g,
            "tension_min_N": float(tension_bounds_N[0]),
            "tension_max_N": float(tension_bounds_N[1]),
        },
        "cables": cables,
    }


def cdfp_robot(section: dict, name: str = "cdfp") -> dict:
    """Robot data of the CDFP of a ``cdfp`` config section (geometry from ``cdfp.geometry``),
    with the one-branch strut of ``cdfp.auxiliary.one_branch`` (:func:`fastcdpr.mechanisms.cdfp.cdfp_robot_data`)."""
    from fastcdpr.studies.cdfp_aux import one_branch

    cdfp = CDFP.from_config(section)
    return cdfp_robot_data(cdfp, one_branch(section["auxiliary"]["one_branch"], cdfp.weight_N), name)


def _plain(value):
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, (np.floating, np.integer)):
        return value.item()
    return value


def robot_yaml(data: dict, header: str) -> str:
    """YAML text of robot data with ``header`` as a comment block (floats round-trip exactly)."""
    comment = "".join(f"# {line}".rstrip() + "\n" for line in header.splitlines())
    return comment + yaml.safe_dump(_plain(data), sort_keys=False, default_flow_style=None, width=110)


def write_paper_robots(config: dict, folder) -> list:
    """Write ``ufm.yaml`` (preliminary design), ``ufm_optimised_paper.yaml``,
    ``fast_six_tower.yaml`` and ``cdfp.yaml`` from a config mapping into ``folder``."""
    from pathlib import Path

    from fastcdpr.studies.aas import mechanism_from_config

    folder = Path(folder)
    header = (
        "GENERATED by `python -m fastcdpr.robots.generate config/config.yaml robots` from the {what} of\n"
        "config/config.yaml ({paper}); edit the config and regenerate rather than this file."
    )
    ufm = config["ufm"]
    jobs = [
        ("ufm", ufm_robot(ufm["model"], ufm["designs"]["preliminary"]), "ufm preliminary design", "ufm paper, sec. III.A"),
        ("ufm_optimised_paper", ufm_robot(ufm["model"], ufm["designs"]["optimised_paper"], "ufm_optimised_paper"),
         "ufm optimised design", "ufm paper, sec. III.B"),
        ("fast_six_tower", six_tower_robot(mechanism_from_config(config["aas"]["mechanism"])),
         "aas mechanism (tension limits: the public FAST model's 120-1200 kN)", "aas paper, Table 1"),
        ("cdfp", cdfp_robot(config["cdfp"]), "cdfp geometry, model and one-branch strut", "cdfp paper, Table A1 as fitted"),
    ]
    written = []
    for stem, data, what, paper in jobs:
        path = folder / f"{stem}.yaml"
        path.write_text(robot_yaml(data, header.format(what=what, paper=paper)))
        written.append(path)
    return written


if __name__ == "__main__":
    import sys

    with open(sys.argv[1]) as fh:
        for p in write_paper_robots(yaml.safe_load(fh), sys.argv[2]):
            print(p)
