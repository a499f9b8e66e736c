"""The golden digests from Python equal kernel/src/golden.rs, for every scalar."""

import re

import pytest

import swirl
from conftest import ROOT


def committed():
    """(scalar, digest) pairs of GOLDEN in kernel/src/golden.rs, read from the file."""
    text = (ROOT / "kernel" / "src" / "golden.rs").read_text()
    block = text[text.index("pub const GOLDEN") :].split("];", 1)[0]
    pairs = re.findall(r'\("(\w+)",\s*0x([0-9a-f_]+)\)', block)
    return [(name, int(hexd.replace("_", ""), 16)) for name, hexd in pairs]


def test_golden_table_read():
    assert [n for n, _ in committed()] == ["f32", "f64", "I16F48", "I32F32"]


@pytest.mark.parametrize("name, digest", committed())
def test_golden_digest(name, digest):
    w = swirl.World.golden(name)
    assert w.scalar == name and len(w) == 65
    w.step(2000)
    assert w.state_digest() == digest


def test_golden_digest_in_steps_of_one():
    w = swirl.World.golden("f32")
    for _ in range(2000):
        w.step(1)
    assert w.state_digest() == dict(committed())["f32"]


def test_fixed_is_i16f48():
    w = swirl.World.golden("fixed")
    w.step(2000)
    assert w.state_digest() == dict(committed())["I16F48"]
