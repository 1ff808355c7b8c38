"""The event schedule of the callbacks (`sphcore.callbacks.Every`): each event acts once, also
when a chunk ends a hair before it."""

from types import SimpleNamespace

from sphcore.callbacks import EVENT_EPS, Every


class Counter(Every):
    key = "n"

    def __init__(self, every):
        super().__init__(every)
        self.times = []

    def act(self, sim):
        self.times.append(sim.t)


def test_a_step_ending_just_before_an_event_acts_once_and_moves_on():
    # a chunk runs to t_event - EVENT_EPS and stops at the first step at or past it: here 0.4 ns
    # before the probe time 0.1394 s (every 0.2 ms). Before the fix the next event stayed 0.1394 and
    # the time loop sampled the same time without end (a Lobovsky run hung with 2.7 GB of samples).
    cb = Counter(0.0002)
    cb.k = 697
    sim = SimpleNamespace(t=0.1394 - 0.4 * EVENT_EPS)
    cb.at_event(sim)
    assert cb.times == [sim.t] and cb.next_time() > sim.t + EVENT_EPS
    cb.at_event(sim)                      # the same time again: no second sample
    assert len(cb.times) == 1


def test_events_at_every_multiple():
    cb = Counter(0.1)
    for t in (0.0, 0.05, 0.1 - 0.5 * EVENT_EPS, 0.13, 0.2 + 1e-4, 0.45):
        cb.at_event(SimpleNamespace(t=t))
    assert cb.times == [0.0, 0.1 - 0.5 * EVENT_EPS, 0.2 + 1e-4, 0.45]
    assert cb.next_time() == 0.5
