"""swirl from Python: the horizontal Brazil nut effect (2D DEM of beads in a
swirled circular plate) with NumPy arrays.

The same kernel, scenarios, runs, checkpoints and sweeps as the ``swirl``
command-line tool, bit for bit::

    import swirl
    world = swirl.World(swirl.Scenario("fig1"))
    world.step(1000)
    world.positions        # (N, 2) float64 array, cm
    world.observe().r_cm   # cm

Units are the scenario's (CGS for the presets: cm, g, s). Every bad input
raises :class:`SwirlError` (a ``ValueError``) with the CLI's message.
"""

from __future__ import annotations

import csv
import io
import json
import math
import os
from dataclasses import dataclass, field
from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from . import _swirl
from ._swirl import SwirlError

__all__ = [
    "SwirlError",
    "Scenario",
    "World",
    "Observables",
    "Frame",
    "RunDir",
    "run",
    "sweep",
    "read_run",
    "presets",
    "keys",
]

__version__ = "0.1.0"

PathLike = Union[str, "os.PathLike[str]"]
Columns = Dict[str, np.ndarray]


def presets() -> Dict[str, str]:
    """The built-in scenarios: name -> one-line description (``swirl presets``)."""
    return dict(_swirl.presets())


def keys() -> List[Tuple[str, str, str]]:
    """Every scenario key as ``(key, default, meaning with units)``;
    ``default`` is ``"required"`` or ``"-"`` (optional, no default)."""
    return list(_swirl.keys())


class Scenario:
    """A validated scenario: the same keys, defaults, units and errors as
    the CLI's scenario TOML (see ``docs/scenario.md`` and :func:`keys`).

    Build one from a preset, a TOML file or TOML text, then keyword
    overrides applied in order, like ``swirl run --set KEY=VALUE``::

        Scenario("fig1")                          # a preset
        Scenario("fig1", N=200, eps=0.9)          # a preset, overridden
        Scenario(file="my.toml", seed=3)          # a scenario file
        Scenario(N=40, d=0.3, m=0.39, R=4.5, A=1.5, w=7.54)
        Scenario("fig1", **{"intruder[0].M": 2.0})

    Values are Python bools, ints, floats, strings, lists and dicts
    (an intruder: ``intruder=[{"D": 0.67, "M": 10.04, "r0": 6.0}]``).
    Setting one of ``f``/``w``, ``k``/``max_overlap`` or
    ``dt``/``steps_per_contact`` removes the other, as ``--set`` does.

    Raises :class:`SwirlError` naming the key at fault.
    """

    __slots__ = ("_native",)

    def __init__(
        self,
        preset: Optional[str] = None,
        *,
        file: Optional[PathLike] = None,
        toml: Optional[str] = None,
        **overrides: Any,
    ) -> None:
        path = None if file is None else os.fspath(file)
        self._native = _swirl.NativeScenario.build(
            preset, path, toml, list(overrides.items())
        )

    @classmethod
    def _wrap(cls, native: "_swirl.NativeScenario") -> "Scenario":
        s = cls.__new__(cls)
        s._native = native
        return s

    def with_(self, **overrides: Any) -> "Scenario":
        """A copy with more overrides applied (the same rules as the
        constructor's)."""
        return Scenario._wrap(self._native.with_overrides(list(overrides.items())))

    def to_toml(self) -> str:
        """The scenario as commented TOML: what a run's ``scenario.toml``
        holds, and a file the CLI runs (``swirl run FILE``)."""
        return self._native.to_toml()

    def _summary(self) -> Dict[str, Any]:
        return self._native.summary()

    @property
    def n_beads(self) -> int:
        """Background beads ``N``."""
        return int(self._summary()["N"])

    @property
    def n_intruders(self) -> int:
        """Intruders."""
        return int(self._summary()["intruders"])

    @property
    def periods(self) -> float:
        """Run length in drive periods (``periods``)."""
        return float(self._summary()["periods"])

    @property
    def sample_every(self) -> float:
        """Sampling interval in drive periods (``sample_every``)."""
        return float(self._summary()["sample_every"])

    @property
    def period(self) -> float:
        """Drive period ``2 pi / w`` (time unit: s for the presets)."""
        return float(self._summary()["period"])

    @property
    def dt(self) -> float:
        """The resolved time step (time unit)."""
        return float(self._summary()["dt"])

    @property
    def stiffness(self) -> float:
        """The resolved contact stiffness ``k`` (mass / time², g/s²)."""
        return float(self._summary()["k"])

    @property
    def seed(self) -> int:
        """Placement seed (``seed``)."""
        return int(self._summary()["seed"])

    @property
    def scalar(self) -> str:
        """Kernel scalar type: ``"f32"``, ``"f64"`` or ``"fixed"``."""
        return str(self._summary()["scalar"])

    @property
    def world(self) -> str:
        """The kernel world that steps it (``world``): ``"pairs"`` (the
        default, the faster), ``"plain"`` or ``"threads"``; every world
        gives the same bits and checkpoints."""
        return str(self._summary()["world"])

    @property
    def name(self) -> Optional[str]:
        """The scenario's ``name``, if any."""
        return self._summary()["name"]

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Scenario) and self._native == other._native

    def __repr__(self) -> str:
        s = self._summary()
        label = self._native.origin()[0]
        return (
            f"Scenario({label!r}: N={s['N']}, intruders={s['intruders']}, "
            f"periods={s['periods']}, seed={s['seed']}, scalar={s['scalar']!r})"
        )


@dataclass(frozen=True)
class Observables:
    """The observables of one state, in the scenario's units (CGS for the
    presets); the columns of ``timeseries.csv``.

    Attributes:
        time: simulated time (s).
        cm: centre of mass of the background beads, ``(x, y)`` (cm).
        cm_velocity: its velocity, ``(vx, vy)`` (cm/s).
        r_cm: distance of the CM from the plate centre (cm).
        theta_deg: phase lag of the CM behind the drive, in (-180, 180] (degrees).
        w_s: cluster spin about the CM, ``L / I`` (rad/s, positive counter-clockwise).
        e_cm: kinetic energy of the CM motion, ``½ (Σ m) |v_cm|²`` (erg = g cm²/s²).
        v_r: mean radial velocity of the background beads (cm/s).
        kinetic_energy: total kinetic energy, intruders included (erg).
        r_intruder: each intruder's distance from the background CM (cm).
    """

    time: float
    cm: Tuple[float, float]
    cm_velocity: Tuple[float, float]
    r_cm: float
    theta_deg: float
    w_s: float
    e_cm: float
    v_r: float
    kinetic_energy: float
    r_intruder: Tuple[float, ...] = field(default=())


def _array(data: bytes, dtype: Any, shape: Tuple[int, ...]) -> np.ndarray:
    # np.frombuffer over immutable bytes: a read-only array that owns its copy.
    return np.frombuffer(data, dtype=dtype).reshape(shape)


class World:
    """A kernel world: the scenario's beads placed from its seed, stepped in
    the chosen scalar type. The same world ``swirl run`` builds and steps,
    so the same scenario, seed and scalar give the same bits.

    Args:
        scenario: the scenario (or a preset name).
        scalar: ``"f32"``, ``"f64"`` or ``"fixed"`` (I16F48); default: the
            scenario's ``scalar`` key.
        seed: placement seed; default: the scenario's ``seed`` key.
        world: the kernel world that steps it, ``"pairs"`` (faster),
            ``"plain"`` or ``"threads"``; default: the scenario's ``world``
            key (``"pairs"``). The same bits whichever.

    The bead arrays (:attr:`positions`, :attr:`velocities`, :attr:`radii`,
    :attr:`masses`, :attr:`species`) are **copies**, made at each access and
    read-only: the kernel keeps its state in its own scalar type and scaled
    units, so no view of it can be handed out; writing to a copy would not
    change the world, hence read-only.

    Raises :class:`SwirlError` for a bad scenario or a failed step.
    """

    __slots__ = ("_native",)

    def __init__(
        self,
        scenario: Union[Scenario, str],
        scalar: Optional[str] = None,
        seed: Optional[int] = None,
        world: Optional[str] = None,
    ) -> None:
        if isinstance(scenario, str):
            scenario = Scenario(scenario)
        if not isinstance(scenario, Scenario):
            raise SwirlError(
                f"scenario: expected a swirl.Scenario or a preset name, not {type(scenario).__name__}"
            )
        overrides: Dict[str, Any] = {}
        if scalar is not None:
            overrides["scalar"] = scalar
        if seed is not None:
            overrides["seed"] = seed
        if world is not None:
            overrides["world"] = world
        if overrides:
            scenario = scenario.with_(**overrides)
        self._native = _swirl.NativeWorld(scenario._native)

    @classmethod
    def _wrap(cls, native: "_swirl.NativeWorld") -> "World":
        w = cls.__new__(cls)
        w._native = native
        return w

    @classmethod
    def golden(cls, scalar: str) -> "World":
        """The kernel's golden-digest scene (``swirl_kernel::golden``) before
        its first step: 64 beads and a steel intruder in a 3.3 cm plate, in
        scalar ``"f32"``, ``"f64"``, ``"fixed"``/``"I16F48"`` or ``"I32F32"``.
        After ``step(2000)`` its :meth:`state_digest` equals the committed
        golden digest of that scalar. It has no scenario (:meth:`save`
        refuses it)."""
        return cls._wrap(_swirl.NativeWorld.golden(scalar))

    @classmethod
    def load(cls, path: PathLike) -> "World":
        """The world of a checkpoint file, or of a run directory's
        ``checkpoint.bin`` (written by ``swirl run`` or :meth:`save`), bit
        for bit, with its scenario."""
        return cls._wrap(_swirl.NativeWorld.load(os.fspath(path)))

    def save(self, path: PathLike) -> None:
        """Writes this world as a checkpoint in the CLI's ``checkpoint.bin``
        format, atomically; :meth:`load` continues it bit for bit, and so
        does ``swirl run --from-checkpoint PATH [--out DIR] [--periods P]``,
        in a new run directory whose ``timeseries.csv`` holds the samples
        from this state on (the rows an uninterrupted run has there).
        ``swirl run --resume`` needs a whole run directory, which a World
        does not keep, so it refuses a bare saved world."""
        self._native.save(os.fspath(path))

    def step(self, n: int = 1) -> None:
        """Steps ``n`` times (``n`` >= 0) with the GIL released, so other
        Python threads run meanwhile. A failed step raises
        :class:`SwirlError` with the kernel's message; Ctrl-C raises
        ``KeyboardInterrupt`` within about a second."""
        if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 0:
            raise SwirlError(f"step: n must be a non-negative integer, not {n!r}")
        self._native.step(int(n))

    def run(self, periods: float) -> None:
        """Steps ``round(periods T / dt)`` times: ``periods`` more drive
        periods (``T``, the scenario's period; ``periods`` >= 0)."""
        sc = self.scenario
        if sc is None:
            raise SwirlError("run: the golden scene has no drive period; use step(n)")
        try:
            p = float(periods)
        except (TypeError, ValueError):
            raise SwirlError(f"periods: expected a number, not {periods!r}") from None
        if not math.isfinite(p) or p < 0:
            raise SwirlError(f"periods: must be finite and >= 0, got {p}")
        self.step(int(round(p * sc.period / self.dt)))

    @property
    def scenario(self) -> Optional[Scenario]:
        """The scenario (with ``scalar`` and ``seed`` as used); ``None`` for
        the golden scene."""
        native = self._native.scenario
        return None if native is None else Scenario._wrap(native)

    @property
    def steps(self) -> int:
        """Steps taken since placement."""
        return self._native.steps

    @property
    def time(self) -> float:
        """Simulated time (s for the presets)."""
        return self._native.time

    @property
    def dt(self) -> float:
        """Time step (s)."""
        return self._native.dt

    @property
    def stiffness(self) -> float:
        """Contact stiffness ``k`` (g/s²)."""
        return self._native.stiffness

    @property
    def scalar(self) -> str:
        """The kernel scalar type's name: ``f32``, ``f64``, ``I16F48``, ``I32F32``."""
        return self._native.scalar_name

    @property
    def capacity(self) -> int:
        """The world's const capacity (the smallest of the host's that holds the beads)."""
        return self._native.capacity

    def __len__(self) -> int:
        """Beads, intruders included."""
        return len(self._native)

    def _beads(self) -> Tuple[bytes, bytes, bytes, bytes, bytes]:
        return self._native.beads()

    @property
    def positions(self) -> np.ndarray:
        """Bead positions, shape (N, 2), float64, cm, in the plate frame
        (origin at the plate's centre, which circles with the drive). A
        read-only copy."""
        n = len(self)
        return _array(self._beads()[0], np.float64, (n, 2))

    @property
    def velocities(self) -> np.ndarray:
        """Bead velocities relative to the plate, shape (N, 2), float64,
        cm/s. A read-only copy."""
        n = len(self)
        return _array(self._beads()[1], np.float64, (n, 2))

    @property
    def radii(self) -> np.ndarray:
        """Bead radii, shape (N,), float64, cm. A read-only copy."""
        return _array(self._beads()[2], np.float64, (len(self),))

    @property
    def masses(self) -> np.ndarray:
        """Bead masses, shape (N,), float64, g. A read-only copy."""
        return _array(self._beads()[3], np.float64, (len(self),))

    @property
    def species(self) -> np.ndarray:
        """Bead species, shape (N,), uint8: 0 background, 1 intruder
        (intruders come first, in the scenario's order). A read-only copy."""
        return _array(self._beads()[4], np.uint8, (len(self),))

    def observe(self) -> Observables:
        """The observables of the current state (see :class:`Observables`
        for the units): the values of a ``timeseries.csv`` row."""
        row, cm_v = self._native.observe()
        return Observables(
            time=row[0],
            cm=(row[1], row[2]),
            cm_velocity=(cm_v[0], cm_v[1]),
            r_cm=row[3],
            theta_deg=row[4],
            w_s=row[5],
            e_cm=row[6],
            v_r=row[7],
            kinetic_energy=row[8],
            r_intruder=tuple(row[9:]),
        )

    def state_digest(self) -> int:
        """FNV-1a 64 digest of the kernel state (``summary.json``'s
        ``state_digest`` is its 16-digit hex): bit-identical states, equal
        digests."""
        return self._native.state_digest()

    def __repr__(self) -> str:
        return f"World({len(self)} beads, {self.scalar}, step {self.steps}, t = {self.time:.6g} s)"


def _parse_csv(text: str) -> Tuple[List[str], List[List[str]]]:
    rows = list(csv.reader(io.StringIO(text)))
    if not rows:
        raise SwirlError("empty CSV")
    return rows[0], rows[1:]


def _column(cells: Sequence[str], text: bool = False) -> np.ndarray:
    """Floats if every non-empty cell is a number (empty: NaN), else (or
    with ``text``) strings."""
    if text:
        return np.array(list(cells), dtype=object)
    try:
        return np.array([float(c) if c != "" else math.nan for c in cells], dtype=np.float64)
    except ValueError:
        return np.array(list(cells), dtype=object)


def _table(text: str, frame: Optional[bool], texts: Sequence[str] = ()) -> Any:
    header, rows = _parse_csv(text)
    cols = {
        name: _column([r[i] if i < len(r) else "" for r in rows], name in texts)
        for i, name in enumerate(header)
    }
    return _maybe_frame(cols, frame)


def _maybe_frame(cols: Columns, frame: Optional[bool]) -> Any:
    if frame is False:
        return cols
    try:
        import pandas as pd
    except ImportError:
        if frame:
            raise SwirlError("frame=True needs pandas (pip install pandas)") from None
        return cols
    return pd.DataFrame(cols)


def _run_scenario(
    scenario: Union[Scenario, str],
    periods: Optional[float],
    sample_every: Optional[float],
    seed: Optional[int],
    scalar: Optional[str],
) -> Scenario:
    if isinstance(scenario, str):
        scenario = Scenario(scenario)
    if not isinstance(scenario, Scenario):
        raise SwirlError(
            f"scenario: expected a swirl.Scenario or a preset name, not {type(scenario).__name__}"
        )
    o: Dict[str, Any] = {}
    for key, v in (("periods", periods), ("sample_every", sample_every)):
        if v is not None:
            o[key] = float(v) if isinstance(v, (int, np.integer)) and not isinstance(v, bool) else v
    if seed is not None:
        o["seed"] = seed
    if scalar is not None:
        o["scalar"] = scalar
    return scenario.with_(**o) if o else scenario


def run(
    scenario: Union[Scenario, str],
    periods: Optional[float] = None,
    sample_every: Optional[float] = None,
    *,
    seed: Optional[int] = None,
    scalar: Optional[str] = None,
    frame: Optional[bool] = None,
) -> Any:
    """Runs a scenario as ``swirl run`` does and returns its time series:
    the columns of ``timeseries.csv`` (``time`` s, ``cm_x``, ``cm_y``,
    ``r_cm`` cm, ``theta_deg`` degrees, ``w_s`` rad/s, ``e_cm`` erg, ``v_r``
    cm/s, ``kinetic_energy`` erg, ``r_intruder_k`` cm), value for value.

    ``periods`` and ``sample_every`` are in drive periods, like the CLI's
    ``--periods`` and ``--sample-every``; ``seed`` and ``scalar`` like
    ``--seed`` and ``--scalar`` (default: the scenario's).

    Returns a pandas DataFrame when pandas is installed (``frame=None``),
    else a ``dict`` of float64 NumPy arrays; ``frame=False`` always gives
    the dict, ``frame=True`` requires pandas. The GIL is released while it
    runs.
    """
    s = _run_scenario(scenario, periods, sample_every, seed, scalar)
    text, _digest = _swirl.run_timeseries(s._native)
    return _table(text, frame)


def _timeseries_csv(scenario: Scenario) -> Tuple[str, int]:
    """The run's ``timeseries.csv`` text and final state digest (tests)."""
    return _swirl.run_timeseries(scenario._native)


def sweep(
    scenario: Union[Scenario, str],
    grid: Mapping[str, Union[str, Sequence[Any]]],
    seeds: int = 1,
    jobs: int = 0,
    *,
    frame: Optional[bool] = None,
) -> Any:
    """Runs a sweep as ``swirl sweep`` does: every point of ``grid`` (the
    cartesian product of its axes, the first varying slowest) with
    ``seeds`` seeds from the scenario's, on ``jobs`` threads (0: all cores),
    the GIL released meanwhile.

    ``grid`` maps scenario keys (any override key, e.g. ``"N"``,
    ``"intruder[0].M"``) to a list of values or a ``"START:STOP:STEP"``
    string (inclusive). Returns ``runs.csv``'s table: ``run``, the swept
    keys, ``seed``, the time means over the averaging window (``r_cm`` cm,
    ``theta_deg``, ``theta_resultant``, ``w_s`` rad/s, ``e_cm`` erg, ``v_r``
    cm/s, ``kinetic_energy`` erg; per intruder ``r_intruder_k`` cm and
    ``drift_k`` cm/s), ``failed`` (the step error, empty if none) and
    ``state_digest`` (the kernel state's digest, 16 hex digits, as text). A
    DataFrame when pandas is installed, else a dict (see :func:`run`).
    """
    if isinstance(scenario, str):
        scenario = Scenario(scenario)
    if not isinstance(scenario, Scenario):
        raise SwirlError(
            f"scenario: expected a swirl.Scenario or a preset name, not {type(scenario).__name__}"
        )
    if not isinstance(grid, Mapping):
        raise SwirlError("grid: expected a mapping of key -> values")
    for name, v in (("seeds", seeds), ("jobs", jobs)):
        if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or v < 0:
            raise SwirlError(f"{name}: expected a non-negative integer, not {v!r}")
    axes = [(str(k), v if isinstance(v, str) else list(v)) for k, v in grid.items()]
    text = _swirl.sweep_runs(scenario._native, axes, int(seeds), int(jobs))
    return _table(text, frame, texts=("failed", "state_digest"))


@dataclass(frozen=True)
class Frame:
    """One ``trajectory.xyz`` frame: ``time`` (s), ``species`` ("B"
    background / "I" intruder per bead), ``positions`` (N, 2) cm,
    ``radii`` (N,) cm, ``velocities`` (N, 2) cm/s."""

    time: float
    species: np.ndarray
    positions: np.ndarray
    radii: np.ndarray
    velocities: np.ndarray


@dataclass(frozen=True)
class RunDir:
    """A CLI output directory read back (:func:`read_run`).

    Attributes:
        path: the directory.
        scenario: ``scenario.toml``, parsed and validated.
        timeseries: ``timeseries.csv`` columns (DataFrame or dict, see :func:`run`).
        summary: ``summary.json`` (``None`` while a run is unfinished).
        frames: ``trajectory.xyz`` frames (empty without ``--dump-every``).
        checkpoint: path of ``checkpoint.bin`` (``None`` if absent): :meth:`World.load` it.
    """

    path: str
    scenario: Scenario
    timeseries: Any
    summary: Optional[Dict[str, Any]]
    frames: List[Frame]
    checkpoint: Optional[str]


def read_run(path: PathLike, *, frame: Optional[bool] = None) -> RunDir:
    """Loads a ``swirl run`` output directory: its scenario, time series,
    summary, trajectory frames and checkpoint path. Raises
    :class:`SwirlError` if it is not one (no ``scenario.toml`` or
    ``timeseries.csv``) or a file is damaged."""
    d = os.fspath(path)
    if not os.path.isdir(d):
        raise SwirlError(f"{d}: not a directory")
    sc_path = os.path.join(d, "scenario.toml")
    ts_path = os.path.join(d, "timeseries.csv")
    for p in (sc_path, ts_path):
        if not os.path.isfile(p):
            raise SwirlError(f"{d}: not a swirl run directory (no {os.path.basename(p)})")
    scenario = Scenario(file=sc_path)
    with open(ts_path, encoding="utf-8") as f:
        text = f.read()
    try:
        timeseries = _table(text, frame)
    except SwirlError as e:
        raise SwirlError(f"{ts_path}: {e}") from None
    summary = None
    sum_path = os.path.join(d, "summary.json")
    if os.path.isfile(sum_path):
        try:
            with open(sum_path, encoding="utf-8") as f:
                summary = json.load(f)
        except ValueError as e:
            raise SwirlError(f"{sum_path}: {e}") from None
    frames: List[Frame] = []
    xyz = os.path.join(d, "trajectory.xyz")
    if os.path.isfile(xyz):
        with open(xyz, encoding="utf-8") as f:
            for t, beads in _swirl.parse_trajectory(f.read()):
                a = np.array([b[1:] for b in beads], dtype=np.float64).reshape(-1, 5)
                frames.append(
                    Frame(
                        time=t,
                        species=np.array([b[0] for b in beads], dtype="<U1"),
                        positions=a[:, 0:2].copy(),
                        radii=a[:, 2].copy(),
                        velocities=a[:, 3:5].copy(),
                    )
                )
    ck = os.path.join(d, "checkpoint.bin")
    return RunDir(
        path=d,
        scenario=scenario,
        timeseries=timeseries,
        summary=summary,
        frames=frames,
        checkpoint=ck if os.path.isfile(ck) else None,
    )
