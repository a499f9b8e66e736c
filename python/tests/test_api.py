"""The Python API: scenarios, worlds, arrays, observables, runs, sweeps."""

import dataclasses
import math

import numpy as np
import pytest

import swirl


def small(**kw):
    """Fig. 4/5's base set-up (100 beads), short."""
    return swirl.Scenario("fig45", **kw)


def test_presets_and_keys():
    p = swirl.presets()
    assert {"fig1", "swirl375", "fig45", "fig7"} <= set(p)
    keys = {k for k, _, _ in swirl.keys()}
    assert {"N", "d", "m", "R", "A", "eps", "seed", "scalar"} <= keys


def test_scenario_from_preset_kwargs_and_file(tmp_path):
    s = swirl.Scenario("fig1")
    assert (s.n_beads, s.n_intruders, s.scalar, s.seed) == (375, 1, "f32", 1)
    assert math.isclose(s.period, 1 / 1.2)
    t = s.with_(N=200, eps=0.9, seed=4)
    assert (t.n_beads, t.seed) == (200, 4)
    assert s.n_beads == 375, "with_ returns a copy"
    k = swirl.Scenario(N=40, d=0.3, m=0.39, R=4.5, A=1.5, w=7.54)
    assert k.n_beads == 40 and math.isclose(k.period, 2 * math.pi / 7.54)
    path = tmp_path / "mine.toml"
    path.write_text(t.to_toml())
    f = swirl.Scenario(file=path)
    assert f == t
    assert swirl.Scenario(toml=t.to_toml()) == t
    m = swirl.Scenario("fig1", **{"intruder[0].M": 2.0})
    assert m != s
    i = swirl.Scenario(
        N=40, d=0.3, m=0.39, R=4.5, A=1.5, w=7.54,
        intruder=[{"D": 0.6, "M": 1.0, "r0": 2.0}],
    )
    assert i.n_intruders == 1


def test_world_arrays():
    w = swirl.World(swirl.Scenario("fig1"))
    n = len(w)
    assert n == 376
    w.step(10)
    assert w.steps == 10 and math.isclose(w.time, 10 * w.dt)
    pos, vel = w.positions, w.velocities
    assert pos.shape == (n, 2) and vel.shape == (n, 2)
    assert pos.dtype == np.float64 and w.radii.shape == (n,)
    assert not pos.flags.writeable, "copies are read-only"
    with pytest.raises(ValueError):
        pos[0, 0] = 1.0
    sp = w.species
    assert sp.dtype == np.uint8 and sp.sum() == 1 and sp[0] == 1
    assert np.allclose(w.radii[sp == 1], 0.67) and np.allclose(w.radii[sp == 0], 0.3)
    assert np.allclose(w.masses[sp == 1], 10.04)
    # Every bead inside the plate (plate frame, cm).
    r = np.hypot(pos[:, 0], pos[:, 1]) + w.radii
    assert (r <= 6.9 + 1e-6).all()
    # A copy: stepping does not change an array already taken.
    before = pos.copy()
    w.step(50)
    assert np.array_equal(pos, before) and not np.array_equal(w.positions, before)


def test_observe_matches_arrays():
    w = swirl.World(small())
    w.step(200)
    o = w.observe()
    assert dataclasses.is_dataclass(o)
    assert math.isclose(o.time, w.time)
    bg = w.species == 0
    m = w.masses[bg]
    cm = (w.positions[bg] * m[:, None]).sum(axis=0) / m.sum()
    assert np.allclose(cm, o.cm, rtol=1e-9, atol=1e-12)
    assert math.isclose(o.r_cm, math.hypot(*o.cm), rel_tol=1e-9)
    ke = 0.5 * (w.masses * (w.velocities**2).sum(axis=1)).sum()
    assert math.isclose(o.kinetic_energy, ke, rel_tol=1e-9)
    assert o.r_intruder == ()


def test_scalars_and_run_periods():
    for scalar, name in (("f32", "f32"), ("f64", "f64"), ("fixed", "I16F48")):
        w = swirl.World(small(), scalar=scalar)
        assert w.scalar == name
        w.run(periods=0.01)
        assert w.steps == round(0.01 * w.scenario.period / w.dt)
    a, b = swirl.World(small(), seed=2), swirl.World(small(), seed=3)
    assert a.state_digest() != b.state_digest()
    assert swirl.World(small(), seed=2).state_digest() == a.state_digest()


@pytest.mark.parametrize("scalar", ["f32", "f64", "fixed"])
def test_every_world_gives_the_same_digest(scalar):
    """The world key (pairs, the default; plain; threads) reaches the
    kernel and changes nothing in the bits: Fig. 1's dense plate, the
    same digest after the same steps."""
    s = swirl.Scenario("fig1", scalar=scalar, seed=4)
    assert s.world == "pairs"
    digests = {}
    for world in ("pairs", "plain", "threads"):
        w = swirl.World(s, world=world)
        assert w.scenario.world == world
        w.step(1500)
        digests[world] = w.state_digest()
    assert len(set(digests.values())) == 1, digests
    assert swirl.Scenario("fig1", world="plain").world == "plain"


def test_step_in_pieces_equals_one_step():
    a, b = swirl.World(small()), swirl.World(small())
    a.step(300)
    for _ in range(30):
        b.step(10)
    assert a.state_digest() == b.state_digest()


def test_run_returns_columns():
    cols = swirl.run(small(), periods=0.05, sample_every=0.01, frame=False)
    assert isinstance(cols, dict)
    assert list(cols)[:9] == [
        "time", "cm_x", "cm_y", "r_cm", "theta_deg", "w_s", "e_cm", "v_r", "kinetic_energy",
    ]
    assert all(v.dtype == np.float64 for v in cols.values())
    assert len(cols["time"]) == 6 and cols["time"][0] == 0.0
    # The last row is the state a World reaches in the same steps.
    w = swirl.World(small())
    w.run(periods=0.05)
    assert cols["time"][-1] == w.time
    assert cols["r_cm"][-1] == w.observe().r_cm


def test_run_dataframe_when_pandas():
    pd = pytest.importorskip("pandas")
    df = swirl.run(small(), periods=0.02, sample_every=0.01)
    assert isinstance(df, pd.DataFrame) and len(df) == 3


def test_sweep_columns():
    t = swirl.sweep(small(periods=0.05, sample_every=0.01), {"N": [40, 60]}, seeds=2, jobs=2, frame=False)
    assert list(t["run"]) == [0, 1, 2, 3]
    assert list(t["N"]) == [40, 40, 60, 60]
    assert list(t["seed"]) == [1, 2, 1, 2]
    assert all(f == "" for f in t["failed"])
    assert np.isfinite(t["r_cm"]).all()
    # A sweep run is the run of its scenario: the same time means.
    one = swirl.sweep(small(periods=0.05, sample_every=0.01, N=60, seed=2), {"eps": [0.96]}, frame=False)
    assert one["r_cm"][0] == t["r_cm"][3]
