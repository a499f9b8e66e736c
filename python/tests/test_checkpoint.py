"""Checkpoints round-trip between Python and the CLI, bit for bit."""

import json

import swirl


def summary(out):
    return json.loads((out / "summary.json").read_text())


def digest_of(out):
    return summary(out)["state_digest"]


def test_cli_checkpoint_loads_in_python_and_continues(cli, tmp_path):
    short, long = tmp_path / "short", tmp_path / "long"
    cli("run", "--preset", "fig45", "--periods", 0.1, "--out", short, "--quiet")
    cli("run", "--preset", "fig45", "--periods", 0.2, "--out", long, "--quiet")
    w = swirl.World.load(short)  # the directory's checkpoint.bin
    assert f"{w.state_digest():016x}" == digest_of(short)
    assert w.scenario.periods == 0.1
    # On to the longer run's last step (round(0.2 T / dt), which need not
    # be twice round(0.1 T / dt)).
    w.step(summary(long)["steps"] - w.steps)
    assert f"{w.state_digest():016x}" == digest_of(long)


def test_python_checkpoint_is_the_cli_format(cli, tmp_path):
    """A world saved from Python decodes as a CLI checkpoint (World.load reads
    both alike). `swirl run --resume` needs a whole run directory
    (scenario.toml and the timeseries.csv rows the checkpoint counts), which
    a World does not keep: the CLI refuses it with exit 2 naming the
    missing file, changing nothing."""
    s = swirl.Scenario("fig45", periods=0.2, scalar="fixed", seed=3)
    w = swirl.World(s)
    w.run(periods=0.1)
    run = tmp_path / "resumed"
    run.mkdir()
    w.save(run / "checkpoint.bin")
    back = swirl.World.load(run / "checkpoint.bin")
    assert back.state_digest() == w.state_digest() and back.steps == w.steps
    assert back.scenario == s and back.scalar == "I16F48"
    before = sorted(p.name for p in run.iterdir())
    r = cli("run", "--resume", run, "--quiet", check=False)
    assert r.returncode == 2, r.stderr
    assert "scenario.toml" in r.stderr or "timeseries.csv" in r.stderr, r.stderr
    assert sorted(p.name for p in run.iterdir()) == before


def test_save_load_in_python(tmp_path):
    w = swirl.World(swirl.Scenario("fig1", N=100))
    w.step(123)
    w.save(tmp_path / "c.bin")
    v = swirl.World.load(tmp_path / "c.bin")
    assert (v.steps, v.state_digest(), v.time) == (w.steps, w.state_digest(), w.time)
    w.step(77)
    v.step(77)
    assert v.state_digest() == w.state_digest()
