"""The CDFP (cdfp paper) as robot-file data, in its base frame, with the one-branch auxiliary
strut of section 4.2; its poses are :func:`fastcdpr.papers.cdfp.mechanism.cdfp_poses`."""

from fastcdpr.papers.cdfp.aux_study import one_branch
from fastcdpr.papers.cdfp.mechanism import CDFP, cdfp_robot_data
from fastcdpr.papers.cdfp.settings import OneBranch


def cdfp_robot(section: dict, name: str = "cdfp") -> dict:
    """Robot data of the CDFP of a ``cdfp`` config section (geometry from ``cdfp.geometry``),
    with the one-branch strut of ``cdfp.auxiliary.one_branch`` (:func:`fastcdpr.papers.cdfp.mechanism.cdfp_robot_data`)."""
    cdfp = CDFP.from_config(section)
    return cdfp_robot_data(cdfp, one_branch(OneBranch.from_config(section["auxiliary"]["one_branch"]), cdfp.weight_N), name)
