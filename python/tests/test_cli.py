"""swirl.run, swirl.sweep and swirl.read_run against the `swirl` binary."""

import csv
import json

import numpy as np
import pytest

import swirl


@pytest.mark.parametrize("scalar", ["f32", "f64", "fixed"])
def test_run_equals_cli_timeseries(cli, tmp_path, scalar):
    out = tmp_path / "run"
    cli("run", "--preset", "fig1", "--periods", 0.1, "--sample-every", 0.02,
        "--scalar", scalar, "--seed", 5, "--out", out, "--quiet")
    s = swirl.Scenario("fig1", periods=0.1, sample_every=0.02, scalar=scalar, seed=5)
    text, digest = swirl._timeseries_csv(s)
    assert text == (out / "timeseries.csv").read_text()
    summary = json.loads((out / "summary.json").read_text())
    assert f"{digest:016x}" == summary["state_digest"]
    # The columns: the CSV's numbers exactly (shortest round-trip text).
    cols = swirl.run("fig1", periods=0.1, sample_every=0.02, scalar=scalar, seed=5, frame=False)
    with open(out / "timeseries.csv") as f:
        rows = list(csv.reader(f))
    assert list(cols) == rows[0]
    for j, name in enumerate(rows[0]):
        assert np.array_equal(cols[name], np.array([float(r[j]) for r in rows[1:]]))


def test_world_equals_cli_run(cli, tmp_path):
    out = tmp_path / "run"
    cli("run", "--preset", "fig45", "--periods", 0.2, "--out", out, "--quiet")
    w = swirl.World("fig45")
    w.run(periods=0.2)
    summary = json.loads((out / "summary.json").read_text())
    assert summary["steps"] == w.steps
    assert f"{w.state_digest():016x}" == summary["state_digest"]


def test_read_run(cli, tmp_path):
    out = tmp_path / "run"
    cli("run", "--preset", "fig1", "--periods", 0.05, "--sample-every", 0.01,
        "--dump-every", 0.025, "--out", out, "--quiet")
    r = swirl.read_run(out, frame=False)
    assert r.scenario == swirl.Scenario("fig1", periods=0.05, sample_every=0.01)
    assert len(r.timeseries["time"]) == 6
    assert r.summary["n_beads"] == 375
    assert len(r.frames) == 3 and r.frames[0].time == 0.0
    period = r.scenario.period
    assert np.allclose([f.time for f in r.frames], [0, 0.025 * period, 0.05 * period], atol=1e-4)
    assert r.frames[-1].positions.shape == (376, 2) and (r.frames[-1].species == "I").sum() == 1
    # Each frame is the state a World reaches at that step, to the bit
    # (the frames are written with shortest round-trip digits).
    w = swirl.World(r.scenario)
    for f in r.frames:
        w.step(round(f.time / w.dt) - w.steps)
        assert np.array_equal(f.positions, w.positions)
        assert np.array_equal(f.velocities, w.velocities)
        assert np.array_equal(f.radii, w.radii)
    c = swirl.World.load(r.checkpoint)
    assert f"{c.state_digest():016x}" == r.summary["state_digest"]

def test_sweep_equals_cli_runs_csv(cli, tmp_path):
    out = tmp_path / "sweep"
    cli("sweep", "--preset", "fig45", "--set", "sample_every=0.01", "--grid", "N=40,60",
        "--seeds", 2, "--periods", 0.05, "--jobs", 2, "--out", out, "--quiet")
    s = swirl.Scenario("fig45", periods=0.05, sample_every=0.01)
    ours = swirl.sweep(s, {"N": [40, 60]}, seeds=2, jobs=2, frame=False)
    with open(out / "runs.csv") as f:
        rows = list(csv.reader(f))
    assert list(ours) == rows[0]
    for j, name in enumerate(rows[0]):
        theirs = [r[j] for r in rows[1:]]
        if name in ("failed", "state_digest"):
            assert list(ours[name]) == theirs
        else:
            assert np.array_equal(ours[name], np.array([float(x) for x in theirs])), name
