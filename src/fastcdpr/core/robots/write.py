"""Robot data (the mapping a robot file holds) written as a robot file: named points from
arrays, and YAML text whose floats round-trip exactly."""

import numpy as np
import yaml


def named_points(prefix: str, array) -> dict:
    """{prefix1: [x, y, z], prefix2: ...} from the rows of an array of points (m)."""
    return {f"{prefix}{i + 1}": [float(v) for v in row] for i, row in enumerate(np.asarray(array, dtype=float))}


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
