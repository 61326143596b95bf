import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from fastcdpr.core.rotations import axis_angle_matrix, euler_matrix, quaternion_matrix, tilt_matrix, zyx_angles

rng = np.random.default_rng(7)


def test_quaternion_matrix_matches_scipy():
    q = rng.normal(size=(50, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    expected = Rotation.from_quat(q[:, [1, 2, 3, 0]]).as_matrix()  # scipy is scalar-last
    np.testing.assert_allclose(quaternion_matrix(q), expected, atol=1e-14)


def test_axis_angle_matches_scipy_rotvec():
    axis = rng.normal(size=(20, 3))
    axis /= np.linalg.norm(axis, axis=1, keepdims=True)
    angle = rng.uniform(-np.pi, np.pi, 20)
    expected = Rotation.from_rotvec(axis * angle[:, None]).as_matrix()
    np.testing.assert_allclose(axis_angle_matrix(axis, angle), expected, atol=1e-14)


@pytest.mark.parametrize("azimuth_deg", [0.0, 30.0, 135.0, 270.0])
def test_tilt_leans_z_away_from_azimuth(azimuth_deg):
    """eq (3) of ufm: axis [sin a, -cos a, 0], so z leans towards a + 180 deg."""
    a, t = np.radians(azimuth_deg), np.radians(40.0)
    z = tilt_matrix(a, t)[:, 2]
    np.testing.assert_allclose(z, [-np.sin(t) * np.cos(a), -np.sin(t) * np.sin(a), np.cos(t)], atol=1e-15)


def test_euler_matches_scipy_intrinsic_and_zyx_inverts():
    angles = rng.uniform(-1.2, 1.2, size=(30, 3))
    for seq in ("ZYX", "ZYZ"):
        np.testing.assert_allclose(
            euler_matrix(seq, angles), Rotation.from_euler(seq, angles).as_matrix(), atol=1e-14
        )
    np.testing.assert_allclose(zyx_angles(euler_matrix("ZYX", angles)), angles, atol=1e-12)


def test_cross_is_numpys_cross_bit_for_bit():
    from fastcdpr.core.rotations import cross

    rng = np.random.default_rng(3)
    a, b = rng.normal(size=(40, 6, 3)), rng.normal(size=(6, 3))  # broadcasting, as the stiffness uses it
    np.testing.assert_array_equal(cross(a, b), np.cross(a, b))
