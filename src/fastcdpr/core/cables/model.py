"""What every cable model provides: :class:`CableModel`, a group of a robot's cables of one model.

A model is a frozen dataclass subclass in its own module of :mod:`fastcdpr.core.cables`, registered
once with :func:`fastcdpr.core.cables.registry.register` (docs/architecture.md, "Adding a cable
model"). An instance holds ``index``, the positions of its cables in the robot's cable order
(ascending), and the model's own per-cable arrays, declared with :func:`per_cable` (cable axis
last, or next to last for vectors; leading axes batch a robot over designs). What every cable
has (its frame point, platform point, tension bounds, ``ea``) stays on the
:class:`~fastcdpr.core.robots.model.Robot`, in the robot's cable order.

Geometry is batched over poses. ``frame`` (..., k, 3) are the group's frame points (for a
pulley cable the first of its two), ``centres`` (..., 3, k) and ``attach`` (..., k, 3) its
platform points in the base frame (R a_i + p; a pulley cable's pulley centre), ``arms``
(..., k, 3) the same from the platform origin (R a_i). The structure-matrix column of cable i
is [u_i; arm_i x u_i] (``u_i`` the unit force direction on the platform per newton), and its
derivatives with respect to the platform displacement X = [dp; dtheta] (m, rad about the base
axes) follow from those with respect to the attachment point, dc/dX = [I, -[R a]x].
"""

from dataclasses import dataclass, field, fields, replace
from typing import ClassVar

import numpy as np



def _positions(index) -> np.ndarray:
    """A read-only int copy of cable positions."""
    index = np.array(index, dtype=int)
    index.flags.writeable = False
    return index


def per_cable(vector: bool = False, doc: str = ""):
    """A per-cable array field of a model: (..., k) numbers, or (..., k, 3) with ``vector``."""
    return field(metadata={"vector": vector, "doc": doc})


def read_only(a) -> np.ndarray:
    """A float copy of ``a`` that cannot be written to (a robot's arrays)."""
    a = np.array(a, dtype=float)
    a.flags.writeable = False
    return a


@dataclass(frozen=True, eq=False)
class CableModel:
    """The cables of one model in a robot (see the module docstring)."""

    index: np.ndarray  # (k,) int: positions of these cables in the robot's cable order

    name: ClassVar[str]  # the registry's name of the model
    file_model: ClassVar[str]  # what a robot file writes as ``model:`` (a variant shares its base model's)
    needs: ClassVar[tuple[str, ...]]  # keys a cable entry (with its defaults) must have
    forbids: ClassVar[tuple[str, ...]]  # keys a cable entry must not write
    schema: ClassVar[dict] = {}  # JSON Schema of the model's own keys of a cable entry
    summary: ClassVar[str] = ""  # one line for the schema's description of ``model``
    tension_method: ClassVar[str | None] = None  # the method fc.tensions' "auto" uses for robots with these cables
    component_first: ClassVar[bool] = False  # directions() is fastest on component-first memory (see statics)

    def __init_subclass__(cls, **kwargs):
        super().__init_subclass__(**kwargs)
        if "name" in cls.__dict__ and "file_model" not in cls.__dict__:  # a model of its own, not a variant
            cls.file_model = cls.name

    @classmethod
    def selects(cls, cable: dict) -> bool:
        """Whether a variant (``name != file_model``) takes this cable entry from its base model."""
        return True

    @classmethod
    def read(cls, cable: dict, point, fail) -> tuple[list, dict]:
        """The frame point (3,) and the model's per-cable values of one cable entry (its
        defaults merged): ``point(keys, name)`` looks up a frame point named at ``keys`` of
        the entry, ``fail(keys, message)`` refuses the file naming them."""
        raise NotImplementedError

    @classmethod
    def from_rows(cls, index, rows: list[dict]) -> "CableModel":
        """The group of the cables at ``index`` from :meth:`read`'s values, one dict per cable."""
        arrays = {f.name: read_only([row[f.name] for row in rows]) for f in cls.array_fields()}
        return cls(_positions(index), **arrays)

    @classmethod
    def array_fields(cls) -> list:
        """The dataclass fields of the per-cable arrays (all but ``index``)."""
        return [f for f in fields(cls) if f.name != "index"]

    def take(self, rows, positions) -> "CableModel":
        """The group of this group's cables ``rows`` (indices into it), now at ``positions``
        of a robot's cable order (a cable set, :meth:`~fastcdpr.core.robots.model.Robot.subset`)."""
        rows = np.asarray(rows, dtype=int)
        take = {f.name: read_only(np.take(getattr(self, f.name), rows, axis=-2 if f.metadata["vector"] else -1))
                for f in self.array_fields()}
        return replace(self, index=_positions(positions), **take)

    def batch_shapes(self) -> list[tuple]:
        """Leading (batch) axes of the per-cable arrays."""
        return [np.shape(getattr(self, f.name))[:-2 if f.metadata["vector"] else -1] for f in self.array_fields()]

    # --- geometry, batched over poses (see the module docstring) ---

    def directions(self, frame, centres, chords) -> tuple:
        """Unit force directions on the platform (u_x, u_y, u_z), each (..., k); ``chords``
        (..., 3, k) is ``frame - centres`` in that layout (None on the component-first path)."""
        raise NotImplementedError

    def gradients(self, frame, attach) -> tuple:
        """(length (..., k) m, direction u (..., k, 3), dL/dA (..., k, 3), du/dA (..., k, 3, 3))
        with respect to the attachment point A."""
        raise NotImplementedError

    def lengths(self, frame, attach) -> np.ndarray:
        """Cable lengths (..., k), m."""
        return self.gradients(frame, attach)[0]

    def segments(self, frame, attach) -> list[tuple]:
        """The straight pieces of each cable, [(start, end), ...] of (..., k, 3) arrays, for
        interference."""
        raise NotImplementedError

    def axial_stiffness(self, length, tension, ea) -> np.ndarray:
        """dT/dL (..., k), N/m: an elastic cable of axial stiffness EA whose unstrained length
        L0 = L EA / (T + EA) makes T at length L has EA / L0 (eq (18) of the ufm paper)."""
        if not np.all(np.isfinite(ea)):
            raise ValueError(f"stiffness needs ea_N on every {self.name} cable")
        return ea / (length * ea / (tension + ea))

    def sag_forces(self, chords, directions, tension, ea, gravity) -> tuple:
        """Pull on the platform (P, k, K, 3) N at the platform-end tensions ``tension``
        (P, k, K), and the unstrained lengths (P, k, K) (NaN where the model has none), for
        :mod:`fastcdpr.core.wrench_set_sag`: a cable without sag pulls along its direction
        ``directions`` (P, k, 3) at every tension."""
        return tension[..., None] * directions[:, :, None, :], np.full(tension.shape, np.nan)
