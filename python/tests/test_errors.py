"""Every bad input raises swirl.SwirlError (a ValueError) with the host's message."""

import pytest

import swirl


def test_is_a_value_error():
    assert issubclass(swirl.SwirlError, ValueError)


@pytest.mark.parametrize(
    "make, words",
    [
        (lambda: swirl.Scenario("fig9"), ["unknown preset", "fig9"]),
        (lambda: swirl.Scenario("fig1", Nn=3), ["Nn"]),
        (lambda: swirl.Scenario("fig1", N=-3), ["N"]),
        (lambda: swirl.Scenario("fig1", eps=1.5), ["eps"]),
        (lambda: swirl.Scenario("fig1", scalar="f16"), ["scalar"]),
        (lambda: swirl.Scenario("fig1", N=100000), ["N"]),
        (lambda: swirl.Scenario("fig1", d=object()), ["not a scenario value"]),
        (lambda: swirl.Scenario(N=40), ["d"]),
        (lambda: swirl.Scenario(toml="N = [1"), []),
        (lambda: swirl.Scenario(file="/nonexistent/x.toml"), ["cannot read scenario"]),
        (lambda: swirl.Scenario("fig1", toml="N = 3"), ["at most one"]),
        (lambda: swirl.Scenario("fig1", seed=2**70), ["64-bit"]),
        (lambda: swirl.World("fig1", scalar="f16"), ["scalar"]),
        (lambda: swirl.Scenario("fig1", world="fast"), ["world", "fast"]),
        (lambda: swirl.World("fig1", world="Pairs"), ["world", "Pairs"]),
        (lambda: swirl.World("fig1", world=1), ["world"]),
        (lambda: swirl.World(3), ["swirl.Scenario"]),
        (lambda: swirl.World.golden("f16"), ["f16"]),
        (lambda: swirl.World("fig45").step(-1), ["non-negative"]),
        (lambda: swirl.World("fig45").run(periods=float("nan")), ["periods"]),
        (lambda: swirl.run("fig45", periods=-1), ["periods"]),
        (lambda: swirl.run("fig45", sample_every=0), ["sample_every"]),
        (lambda: swirl.sweep("fig45", {"Q": [1]}), ["Q"]),
        (lambda: swirl.sweep("fig45", {"N": "5:1:1"}), ["N"]),
        (lambda: swirl.sweep("fig45", {"N": []}), ["no values"]),
        (lambda: swirl.sweep("fig45", {"N": [40]}, seeds=0), ["seeds"]),
        (lambda: swirl.World.golden("f32").save("/tmp/never-written.bin"), ["golden"]),
        (lambda: swirl.read_run("/nonexistent"), ["not a directory"]),
    ],
)
def test_bad_input_raises_swirl_error(make, words):
    with pytest.raises(swirl.SwirlError) as e:
        make()
    for w in words:
        assert w in str(e.value), str(e.value)


def test_failed_step_raises_and_keeps_the_world():
    # Soft contacts at the coarsest allowed step blow up: the kernel's
    # runaway guard stops the step (as the CLI's bad_inputs test shows).
    s = swirl.Scenario("fig45", N=60, max_overlap=1.0, steps_per_contact=10, mu_k=1.0)
    w = swirl.World(s)
    with pytest.raises(swirl.SwirlError) as e:
        w.run(periods=2)
    assert "the run failed" in str(e.value)
    assert "moved more than a tenth of its radius in one step" in str(e.value)
    assert 0 < w.steps < round(2 * s.period / w.dt)
    assert w.positions.shape == (60, 2)  # the world can still be read


def test_damaged_checkpoints(tmp_path):
    w = swirl.World("fig45")
    w.step(10)
    good = tmp_path / "ok.bin"
    w.save(good)
    data = good.read_bytes()
    for name, bytes_ in [
        ("empty", b""),
        ("magic", b"NOTSWIRL" + data[8:]),
        ("truncated", data[: len(data) // 2]),
        ("flipped", data[:40] + bytes([data[40] ^ 1]) + data[41:]),
        ("trailing", data + b"x"),
    ]:
        p = tmp_path / f"{name}.bin"
        p.write_bytes(bytes_)
        with pytest.raises(swirl.SwirlError, match="checkpoint"):
            swirl.World.load(p)
    with pytest.raises(swirl.SwirlError, match="cannot read checkpoint"):
        swirl.World.load(tmp_path / "missing.bin")
    with pytest.raises(swirl.SwirlError, match="cannot write checkpoint"):
        w.save(tmp_path / "no" / "such" / "dir.bin")


def test_not_a_run_directory(tmp_path):
    with pytest.raises(swirl.SwirlError, match="not a swirl run directory"):
        swirl.read_run(tmp_path)
