"""Any cable robot from one file format: ``schema`` (strict YAML + JSON Schema), ``model``
(the :class:`Robot` and its statics), ``load`` (file -> Robot), ``generate`` (the papers'
mechanisms -> robot files) and ``caspr`` (CASPR models, cables and bodies XML -> robot data)."""

from fastcdpr.core.robots.load import load_robot, robot_from_dict, robot_from_text
from fastcdpr.core.robots.model import Poses, Robot, UnknownCableSet, as_poses, statics
from fastcdpr.core.robots.schema import RobotFileError

__all__ = ["Poses", "Robot", "RobotFileError", "UnknownCableSet", "as_poses", "load_robot", "robot_from_dict",
           "robot_from_text", "statics"]
