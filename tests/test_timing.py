"""The library's one timer (fastcdpr.core.timing) on a deterministic clock."""

import numpy as np

from fastcdpr.core.timing import best_time, call_times, median_time


class FakeClock:
    """A clock that moves only when the timed call runs: by the next of ``steps`` (s)."""

    def __init__(self, steps):
        self.now, self.steps = 0.0, iter(steps)

    def __call__(self):
        return self.now

    def call(self):
        self.now += next(self.steps)


def test_rounds_of_inner_calls_give_the_time_per_call():
    clock = FakeClock([1.0, 3.0, 2.0, 2.0, 5.0, 7.0])
    times = call_times(clock.call, repeats=3, inner=2, clock=clock)
    np.testing.assert_array_equal(times, [2.0, 2.0, 6.0])  # (1 + 3) / 2, (2 + 2) / 2, (5 + 7) / 2


def test_best_and_median_of_the_rounds():
    steps = [4.0, 1.0, 3.0, 9.0, 2.0]
    clock = FakeClock(steps)
    assert best_time(clock.call, 5, clock=clock) == 1.0
    clock = FakeClock(steps)
    assert median_time(clock.call, 5, clock=clock) == 3.0


def test_a_time_budget_stops_after_the_round_that_starts_past_it():
    clock = FakeClock([2.0] * 100)
    times = call_times(clock.call, repeats=100, seconds=5.0, clock=clock)
    assert len(times) == 4  # rounds start at 0, 2, 4 and 6 s: the one at 6 s is the last
    clock = FakeClock([2.0] * 100)
    assert len(call_times(clock.call, repeats=2, seconds=50.0, clock=clock)) == 2  # at most repeats


def test_at_least_one_round_and_wall_time_by_default():
    calls = []
    times = call_times(lambda: calls.append(1), repeats=0)
    assert len(calls) == 1 and times.shape == (1,) and 0.0 <= times[0] < 1.0
