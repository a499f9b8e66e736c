"""Shared fixtures: the repository root, the `swirl` binary, small scenarios."""

import os
import pathlib
import shutil
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


def _find_binary():
    env = os.environ.get("SWIRL_BIN")
    if env:
        return env
    for profile in ("release", "debug"):
        p = ROOT / "target" / profile / "swirl"
        if p.is_file():
            return str(p)
    return shutil.which("swirl")


@pytest.fixture(scope="session")
def swirl_bin():
    """The CLI binary: $SWIRL_BIN, else target/{release,debug}/swirl. CI sets
    SWIRL_BIN, so there a missing binary fails instead of skipping."""
    path = _find_binary()
    if path is None or not os.path.isfile(path):
        if os.environ.get("CI"):
            pytest.fail("the swirl binary is missing (set SWIRL_BIN)")
        pytest.skip("no swirl binary: build it with cargo build --bin swirl or set SWIRL_BIN")
    return path


@pytest.fixture(scope="session")
def cli(swirl_bin):
    """Runs `swirl ARGS...`, returns the completed process (check=True)."""

    def call(*args, check=True):
        return subprocess.run(
            [swirl_bin, *map(str, args)],
            capture_output=True,
            text=True,
            check=check,
            timeout=600,
        )

    return call
