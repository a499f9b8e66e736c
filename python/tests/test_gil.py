"""The kernel steps with the GIL released: two threads step two worlds at once."""

import threading
import time

import swirl


def test_two_threads_step_two_worlds_concurrently():
    big = swirl.World(swirl.Scenario("fig1"))
    small = swirl.World(swirl.Scenario("fig45"))
    # Calibrate: a step() long enough (~0.5 s here) to watch.
    t0 = time.perf_counter()
    big.step(200)
    per_step = (time.perf_counter() - t0) / 200
    n_big = max(2000, int(0.5 / per_step))
    inside = threading.Event()
    done = threading.Event()

    def long_step():
        inside.set()
        big.step(n_big)
        done.set()

    calls_during = 0
    t = threading.Thread(target=long_step)
    t.start()
    inside.wait()
    while not done.is_set():
        small.step(10)  # needs the GIL for the call itself
        calls_during += 1
    t.join()
    # With the GIL held for the whole long step, not one call of the other
    # thread could start while it runs (a handful could slip in before
    # it starts stepping); released, hundreds do.
    assert calls_during >= 20, calls_during
    assert big.steps == 200 + n_big


def test_concurrent_runs_give_the_same_bits():
    worlds = [swirl.World(swirl.Scenario("fig45"), seed=s) for s in (1, 2)]
    threads = [threading.Thread(target=w.step, args=(3000,)) for w in worlds]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for s, w in zip((1, 2), worlds):
        alone = swirl.World(swirl.Scenario("fig45"), seed=s)
        alone.step(3000)
        assert alone.state_digest() == w.state_digest()
