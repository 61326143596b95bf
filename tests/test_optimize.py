import numpy as np

from fastcdpr.core.pso import PSOSettings, particle_swarm

SETTINGS = PSOSettings(n_particles=12, iterations=40, seed=3, w=0.73, c1=1.5, c2=1.5)


def _sphere(x):
    return np.sum((x - 0.3) ** 2, axis=1)


def test_same_seed_same_answer_and_global_state_untouched(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    np.random.seed(123)
    before = np.random.get_state()[1].copy()
    a = particle_swarm(_sphere, np.zeros(3), np.ones(3), SETTINGS)
    b = particle_swarm(_sphere, np.zeros(3), np.ones(3), SETTINGS)
    assert a.cost == b.cost and np.array_equal(a.position, b.position)
    assert np.array_equal(np.random.get_state()[1], before)
    assert not (tmp_path / "report.log").exists()
    np.testing.assert_allclose(a.position, 0.3, atol=0.02)
    assert len(a.history) == SETTINGS.iterations and np.all(np.diff(a.history) <= 0)


def test_particles_stay_in_bounds():
    seen = []

    def cost(x):
        seen.append(x.copy())
        return -x.sum(axis=1)  # pushes every particle against the upper bound

    r = particle_swarm(cost, np.array([-1.0, 2.0]), np.array([1.0, 5.0]), SETTINGS)
    allx = np.concatenate(seen)
    assert np.all(allx >= [-1.0, 2.0]) and np.all(allx <= [1.0, 5.0])
    np.testing.assert_allclose(r.position, [1.0, 5.0], atol=1e-6)
