"""The cable-model registry (fastcdpr.core.cables.registry) and what every model provides: refusals
of unknown models naming file, line and key; the schema built from the registry; each model's
gradients, chained to the pose, against finite differences of its own lengths and
structure-matrix columns, and the elastic kernel's stiffness against the plain per-cable sum;
and the worked example of docs/architecture.md (examples/linear_spring_cable.py), a model
registered from outside the package, against the straight model."""

import dataclasses
import importlib.util
import re
from pathlib import Path

import numpy as np
import pytest

import fastcdpr as fc
from fastcdpr.core.cables.model import CableModel
from fastcdpr.core.cables.registry import MODELS, REQUIRED, file_models, model_of, register
from fastcdpr.core.cables.straight import StraightCables
from fastcdpr.core.robots import RobotFileError, robot_from_text
from fastcdpr.core.robots.model import statics
from fastcdpr.core.rotations import skew
from fastcdpr.core.robots.schema import robot_schema
from fastcdpr.core.disturbance_search import displaced
from tests.test_outlet import outlet_robot

ROOT = Path(__file__).resolve().parents[1]
EXAMPLE = ROOT / "examples" / "linear_spring_cable.py"
COGIRO = fc.shipped_robot("cogiro").read_text()
SPRINGS = COGIRO.replace("model: straight", "model: linear_spring, spring_constant_N_per_m: 2.0e+5")


@pytest.fixture(scope="module")
def spring_model():
    """The example's model, registered for this module's tests and unregistered after them."""
    spec = importlib.util.spec_from_file_location("linear_spring_cable", EXAMPLE)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)  # registers LinearSpringCables
    yield module.LinearSpringCables
    MODELS.pop("linear_spring")


def _robots():
    """One robot per built-in model, and poses where every cable is taut and well defined."""
    cogiro = fc.load_robot(fc.shipped_robot("cogiro"))
    level = [[0.0, 0.0, 2.0, 0.0, 0.0, 0.0], [1.0, 0.5, 2.5, 0.1, -0.05, 0.2], [-2.0, 1.0, 1.5, -0.2, 0.1, 0.0]]
    return {
        "straight": (cogiro, level),
        "outlet": (robot_from_text(outlet_robot(0.15)), level),
        "pulley": (fc.load_robot(fc.shipped_robot("ufm")), [[0.02, -0.01, -1.0, 0.3, 0.1, 0.05], [0.0, 0.0, -1.1, 1.2, 0.2, -0.1]]),
        "catenary": (fc.load_robot(fc.shipped_robot("fast_six_tower")), [[0.0, 0.0, 140.0, 0.0, 0.0, 0.0], [20.0, -10.0, 145.0, 0.1, 0.05, -0.1]]),
    }


ROBOTS = _robots()


def test_the_built_in_models_are_registered_once_each_in_their_own_module():
    assert list(MODELS) == ["straight", "outlet", "pulley", "catenary"]
    assert file_models() == ["straight", "pulley", "catenary"]  # an outlet is a variant of straight in the file
    assert {m.__module__ for m in MODELS.values()} == {f"fastcdpr.core.cables.{n}" for n in MODELS}
    assert set(ROBOTS) == set(MODELS) and all(robot.cables[0].name == name for name, (robot, _) in ROBOTS.items())


@pytest.mark.parametrize("name", list(MODELS))
def test_every_registered_model_provides_every_required_method(name):
    model = MODELS[name]
    for method in REQUIRED:
        owner = next(c for c in model.__mro__ if method in c.__dict__)
        assert owner is not CableModel, f"{name} does not provide {method}"
    assert model.needs and all(isinstance(k, str) for k in (*model.needs, *model.forbids))
    assert not set(model.needs) & set(model.forbids)
    keys = robot_schema()["$defs"]["cable_keys"]["properties"]
    assert set(model.schema) <= set(keys) and all(keys[k] == v for k, v in model.schema.items())


def test_registering_refuses_an_incomplete_model_a_name_twice_and_an_orphan_variant():
    @dataclasses.dataclass(frozen=True, eq=False)
    class Half(CableModel):
        name, needs, forbids = "half", ("frame_point",), ()

        @classmethod
        def read(cls, cable, point, fail):
            return point(("frame_point",), cable["frame_point"]), {}

    with pytest.raises(TypeError, match="'half' does not provide directions, gradients, segments"):
        register(Half)
    with pytest.raises(ValueError, match="'straight' is registered already"):
        register(type("Again", (StraightCables,), {"name": "straight"}))
    with pytest.raises(ValueError, match="'orphan' is a variant of 'nothing', which is not registered"):
        register(type("Orphan", (StraightCables,), {"name": "orphan", "file_model": "nothing"}))
    with pytest.raises(TypeError, match="not a CableModel type"):
        register(dict)
    assert not {"half", "orphan"} & set(MODELS) and MODELS["straight"] is StraightCables


def test_a_cable_entry_selects_its_model_or_the_variant_that_takes_it():
    assert model_of({"model": "straight"}) is MODELS["straight"]
    assert model_of({"model": "straight", "outlet": {}}) is MODELS["outlet"]
    assert model_of({"model": "catenary", "outlet": {}}) is MODELS["catenary"]  # no variant of catenary
    assert model_of({"model": "outlet"}) is None and model_of({}) is None  # a variant is no file model


@pytest.mark.parametrize("where, line", [("cables", 37), ("cable_defaults", 35)])
def test_an_unknown_model_is_refused_naming_file_line_and_key(where, line):
    if where == "cables":
        text = COGIRO.replace("- {name: cable 1, frame_point: B1,", "- {name: cable 1, model: spring, frame_point: B1,")
        key = r"cables\[0\]\.model"
    else:
        text, key = COGIRO.replace("model: straight", "model: spring"), r"cable_defaults\.model"
    assert text != COGIRO
    with pytest.raises(RobotFileError, match=rf"^my\.yaml:{line}: {key}: 'spring' is not one of \['straight', 'pulley', 'catenary'\]"):
        robot_from_text(text, "my.yaml")


def test_the_schema_enum_and_keys_follow_the_registry(spring_model):
    keys = robot_schema()["$defs"]["cable_keys"]["properties"]
    assert keys["model"]["enum"] == ["straight", "pulley", "catenary", "linear_spring"]
    assert "spring_constant_N_per_m" in keys and "linear_spring:" in keys["model"]["description"]
    with pytest.raises(RobotFileError, match=r"^s\.yaml:35: cable_defaults\.ea_N: ea_N has no meaning for a linear_spring cable"):
        robot_from_text(SPRINGS.replace("spring_constant_N_per_m: 2.0e+5", "spring_constant_N_per_m: 2.0e+5, ea_N: 1.0"), "s.yaml")
    with pytest.raises(RobotFileError, match=r"^s\.yaml:37: cables\[0\]: a linear_spring cable needs spring_constant_N_per_m"):
        robot_from_text(SPRINGS.replace(", spring_constant_N_per_m: 2.0e+5", ""), "s.yaml")


def _fd(f, poses, h):
    """Central differences of f(poses) (..., *) along the six displacements: (..., *, 6)."""
    steps = []
    for e in np.eye(6):
        dx = np.broadcast_to(h * e, poses.shape + (6,))
        steps.append((f(displaced(poses, dx)) - f(displaced(poses, -dx))) / (2 * h))
    return np.stack(steps, axis=-1)


def _pose_derivatives(group, frame, attach, arms):
    """(length (..., k), dL/dX (..., k, 6), d column/dX (..., k, 6, 6)) of a group's cables from
    its ``gradients`` through dA/dX = [I, -[arm]x] and d(arm)/dX = [0, -[arm]x], cable by cable."""
    length, u, d_length, d_dir = group.gradients(frame, attach)
    arm_skew = skew(arms)  # (..., k, 3, 3)
    dc = np.concatenate([np.broadcast_to(np.eye(3), arm_skew.shape), -arm_skew], axis=-1)  # (..., k, 3, 6)
    dl = (d_length[..., None, :] @ dc)[..., 0, :]
    du = d_dir @ dc
    d_arm = np.concatenate([np.zeros_like(arm_skew), -arm_skew], axis=-1)
    d_moment = arm_skew @ du - skew(u) @ d_arm  # d(arm x u) = arm x du - u x d(arm)
    return length, dl, np.concatenate([du, d_moment], axis=-2)


@pytest.mark.parametrize("name", list(MODELS))
def test_each_models_pose_derivatives_are_the_finite_differences_of_its_lengths_and_columns(name):
    robot, x = ROBOTS[name]
    (group,) = robot.cables
    poses = fc.poses(robot, x)
    poses = fc.Poses(np.broadcast_to(poses.position, poses.shape + (3,)), poses.rotation)

    def own(p):  # the model's own lengths and structure-matrix columns (..., k) and (..., k, 6)
        st = statics(robot, p)
        attach = st.arms + p.position[..., None, :]
        return group.lengths(robot.frame_points, attach), np.swapaxes(st.A, -1, -2)

    st = statics(robot, poses)
    length, dl, d_column = _pose_derivatives(group, robot.frame_points, st.arms + poses.position[..., None, :], st.arms)
    scale = np.abs(robot.frame_points).max()
    h = 1e-6 * scale
    np.testing.assert_allclose(length, own(poses)[0], rtol=1e-14)
    np.testing.assert_allclose(dl, _fd(lambda p: own(p)[0], poses, h), atol=1e-7)
    np.testing.assert_allclose(d_column, _fd(lambda p: own(p)[1], poses, h), atol=1e-6)
    np.testing.assert_allclose(dl, -np.swapaxes(st.A, -1, -2), atol=1e-12)  # virtual work: the column is -dL/dX


@pytest.mark.parametrize("name", list(MODELS))
def test_the_elastic_kernel_is_the_plain_per_cable_sum(name):
    """elastic_stiffness's elementwise assembly against d(A T)/dX = A dT/dX + sum_i T_i dc_i/dX
    with dT/dX = EA / L0 dL/dX, from the per-cable 6 x 6 derivatives, and the centre of
    mass's [F_g]x [R c]x."""
    from fastcdpr.core.elastic import elastic_stiffness

    robot, x = ROBOTS[name]
    robot = dataclasses.replace(robot, ea=np.full(robot.m, 3.0e6), centre_of_mass=np.array([0.1, -0.05, 0.2]),
                                com_in_base=False)
    poses = fc.poses(robot, x)
    poses = fc.Poses(np.broadcast_to(poses.position, poses.shape + (3,)), poses.rotation)
    tension = np.random.default_rng(4).uniform(1e3, 5e3, poses.shape + (robot.m,))
    (group,) = robot.cables
    st = statics(robot, poses)
    length, dl, d_column = _pose_derivatives(group, robot.frame_points, st.arms + poses.position[..., None, :], st.arms)
    dt = ((tension + robot.ea) / length)[..., None] * dl
    dw = st.A @ dt + np.einsum("...i,...ijk->...jk", tension, d_column)
    com = np.einsum("...ij,j->...i", poses.rotation, robot.centre_of_mass)
    dw[..., 3:, 3:] += skew(-st.q[..., :3]) @ skew(com)
    ours = elastic_stiffness(robot, poses, tension)
    np.testing.assert_allclose(ours.stiffness, -dw, rtol=0, atol=1e-12 * np.abs(dw).max())
    np.testing.assert_allclose(ours.tension_gradient, dt, rtol=0, atol=1e-12 * np.abs(dt).max())
    np.testing.assert_allclose(ours.wrench, (st.A @ tension[..., None])[..., 0] - st.q, rtol=0, atol=1e-12 * tension.max())


def test_the_worked_example_is_the_straight_model_but_for_its_stiffness(spring_model):
    springs, straight = robot_from_text(SPRINGS, "springs.yaml"), fc.load_robot(fc.shipped_robot("cogiro"))
    assert springs.models == ("linear_spring",) * 8 and isinstance(springs.cables[0], spring_model)
    np.testing.assert_array_equal(springs.cables[0].spring_constant, 2.0e5)
    poses = fc.poses(straight, [[0.0, 0.0, 2.0, 0.0, 0.0, 0.0], [1.0, 0.5, 2.5, 0.05, 0.02, 0.1]])
    a, b = statics(springs, poses), statics(straight, poses)
    np.testing.assert_array_equal(a.A, b.A)
    np.testing.assert_array_equal(a.q, b.q)
    np.testing.assert_array_equal(fc.margins(springs, poses).fmi, fc.margins(straight, poses).fmi)
    np.testing.assert_array_equal(fc.interference(springs, poses).min_cable_cable, fc.interference(straight, poses).min_cable_cable)
    tension = fc.tensions(straight, poses).tension
    assert fc.tensions(springs, poses).method.tolist() == ["closed_form"] * 2
    np.testing.assert_array_equal(fc.tensions(springs, poses).tension, tension)
    # with EA chosen per pose so that EA / L0 = (T + EA) / L equals the spring constant, the
    # elastic straight cable has the spring's stiffness; otherwise K differs by
    # sum_i (k_i - EA/L0_i) a_i a_i^T (a_i the columns of A, dL_i/dX = -a_i^T)
    from fastcdpr.core.elastic import cable_lengths, elastic_stiffness

    length = cable_lengths(straight, poses)
    k_spring = elastic_stiffness(springs, poses, tension).stiffness
    for n in range(2):
        ea = 2.0e5 * length[n] - tension[n]
        same = elastic_stiffness(dataclasses.replace(straight, ea=ea), fc.Poses(poses.position[n], poses.rotation[n]),
                                 tension[n]).stiffness
        np.testing.assert_allclose(k_spring[n], same, rtol=1e-10, atol=1e-6)
    ea = np.full(8, 1.0e6)
    k_elastic = elastic_stiffness(dataclasses.replace(straight, ea=ea), poses, tension).stiffness
    k_ea = (tension + ea) / length  # EA / L0
    cols = b.A
    expected = np.einsum("...i,...ji,...ki->...jk", 2.0e5 - k_ea, cols, cols)
    np.testing.assert_allclose(k_spring - k_elastic, expected, rtol=1e-9, atol=1e-6 * np.abs(expected).max())


def test_the_docs_show_the_worked_example_as_it_is_tested():
    """Every line of the Python block of docs/architecture.md's worked example is in the
    example file, in order, so the documented code is the tested code."""
    doc = (ROOT / "docs" / "architecture.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", doc[doc.index("## Adding a cable model"):], flags=re.S)
    assert blocks, "no Python block in 'Adding a cable model'"
    source = EXAMPLE.read_text()
    at = 0
    for line in blocks[0].splitlines():
        at = source.index(line, at) if line.strip() else at
