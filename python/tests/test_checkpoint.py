"""Checkpoints round-trip between Python and the CLI, bit for bit."""

import json

import pytest

import swirl


def summary(out):
    return json.loads((out / "summary.json").read_text())


def digest_of(out):
    return summary(out)["state_digest"]


def test_a_plain_world_checkpoint_continues_a_pairs_run(cli, tmp_path):
    """A world stepped and saved by the plain world, continued by the CLI
    from that checkpoint, ends where one uninterrupted run of the default
    pair-list world ends: the checkpoint does not depend on the world."""
    whole = tmp_path / "whole"
    cli("run", "--preset", "fig45", "--periods", 0.2, "--seed", 5, "--out", whole, "--quiet")
    w = swirl.World(swirl.Scenario("fig45", periods=0.2, seed=5), world="plain")
    w.step(900)
    saved = tmp_path / "plain.bin"
    w.save(saved)
    assert swirl.World.load(saved).scenario.world == "plain"
    out = tmp_path / "continued"
    cli("run", "--from-checkpoint", saved, "--out", out, "--quiet")
    assert digest_of(out) == digest_of(whole)
    assert summary(out)["steps"] == summary(whole)["steps"]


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


def rows(out):
    return (out / "timeseries.csv").read_text().splitlines()


@pytest.mark.parametrize("scalar", ["f32", "fixed"])
def test_python_checkpoint_continues_in_the_cli_bit_for_bit(cli, tmp_path, scalar):
    """World.save, then `swirl run --from-checkpoint`: the same final state
    and the same timeseries.csv rows from the saved state on as one
    uninterrupted CLI run; a byte changed in the file is refused with exit
    2 and no directory is made."""
    whole = tmp_path / "whole"
    cli("run", "--preset", "fig45", "--periods", 0.2, "--scalar", scalar, "--seed", 3,
        "--sample-every", 0.01, "--out", whole, "--quiet")
    w = swirl.World(swirl.Scenario("fig45", periods=0.2, scalar=scalar, seed=3,
                                   sample_every=0.01))
    w.step(777)  # between two samples
    saved = tmp_path / "w.bin"
    w.save(saved)
    out = tmp_path / "continued"
    r = cli("run", "--from-checkpoint", saved, "--out", out, "--quiet")
    assert digest_of(out) == digest_of(whole)
    s = summary(out)
    assert s["steps"] == summary(whole)["steps"]
    assert s["timed_from_step"] == 777, s
    first = s["first_sample"]
    assert first > 0
    assert rows(out)[0] == rows(whole)[0]
    assert rows(out)[1:] == rows(whole)[1 + first:]
    # ... and it loads back into Python at its end, bit for bit.
    assert f"{swirl.World.load(out).state_digest():016x}" == digest_of(whole)
    damaged = bytearray(saved.read_bytes())
    damaged[len(damaged) // 2] ^= 0x01
    bad = tmp_path / "bad.bin"
    bad.write_bytes(bytes(damaged))
    r = cli("run", "--from-checkpoint", bad, "--out", tmp_path / "no", "--quiet", check=False)
    assert r.returncode == 2, r.stderr
    assert "bad.bin" in r.stderr and len(r.stderr.strip().splitlines()) == 1, r.stderr
    assert not (tmp_path / "no").exists()


def test_cli_checkpoint_continues_in_python_and_back(cli, tmp_path):
    """A stopped CLI run's checkpoint, stepped on in Python, saved, and
    finished by the CLI: the uninterrupted run's digest."""
    whole, part = tmp_path / "whole", tmp_path / "part"
    cli("run", "--preset", "fig45", "--periods", 0.3, "--out", whole, "--quiet")
    cli("run", "--preset", "fig45", "--periods", 0.1, "--out", part, "--quiet")
    w = swirl.World.load(part)
    assert f"{w.state_digest():016x}" == digest_of(part)
    w.step(500)
    w.save(tmp_path / "mid.bin")
    out = tmp_path / "end"
    cli("run", "--from-checkpoint", tmp_path / "mid.bin", "--periods", 0.3, "--out", out,
        "--quiet")
    assert digest_of(out) == digest_of(whole)
    first = summary(out)["first_sample"]
    assert rows(out)[1:] == rows(whole)[1 + first:]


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
