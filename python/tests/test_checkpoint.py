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


def test_python_checkpoint_resumes_in_the_cli(cli, tmp_path):
    s = swirl.Scenario("fig45", periods=0.2, scalar="fixed", seed=3)
    w = swirl.World(s)
    w.run(periods=0.1)
    run = tmp_path / "resumed"
    run.mkdir()
    w.save(run / "checkpoint.bin")
    back = swirl.World.load(run / "checkpoint.bin")
    assert back.state_digest() == w.state_digest() and back.steps == w.steps
    assert back.scenario == s and back.scalar == "I16F48"
    cli("run", "--resume", run, "--quiet")
    w.step(summary(run)["steps"] - w.steps)
    assert f"{w.state_digest():016x}" == digest_of(run)
    # The resumed run's timeseries.csv: the header, then the rows of the
    # whole run from the saved step on (samples every 0.05 periods: 0.1,
    # 0.15, 0.2).
    whole_text, _ = swirl._timeseries_csv(s)
    lines = whole_text.splitlines(keepends=True)
    assert (run / "timeseries.csv").read_text() == "".join([lines[0], *lines[-3:]])
    # And the same as a CLI run that was never interrupted.
    whole = tmp_path / "whole"
    cli("run", "--preset", "fig45", "--periods", 0.2, "--scalar", "fixed", "--seed", 3,
        "--out", whole, "--quiet")
    assert digest_of(whole) == digest_of(run)


def test_save_load_in_python(tmp_path):
    w = swirl.World(swirl.Scenario("fig1", N=100))
    w.step(123)
    w.save(tmp_path / "c.bin")
    v = swirl.World.load(tmp_path / "c.bin")
    assert (v.steps, v.state_digest(), v.time) == (w.steps, w.state_digest(), w.time)
    w.step(77)
    v.step(77)
    assert v.state_digest() == w.state_digest()
