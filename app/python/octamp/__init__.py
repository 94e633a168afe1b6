"""octamp from Python: plan, look at a scene, solve a problem, run and compare batches.

Every call runs octamp's own command line in this process, so it takes the options the command
line takes (``octamp solve --help`` lists them), prints the same messages and fails with the same
exit-code classes, raised as the exceptions of :mod:`octamp.errors`. Long calls release the GIL
and stop at Ctrl-C with ``KeyboardInterrupt`` (a batch keeps every finished problem for
``resume=True``). docs/python.md walks through an example.
"""

from __future__ import annotations

import json
import os
import sys
from pathlib import Path
from typing import Callable, Dict, Iterable, Mapping, Optional, Sequence, Union

from . import errors
from .errors import (BadInput, Busy, Error, ExecutionFailed, InternalError, LimitReached,  # noqa: F401
                     MissingDemonstration, NoPlan, OutputError, SceneMismatch, SimulationDiverged, UsageError)
from ._octamp import KeyStep, Scene  # noqa: F401
from . import _octamp
from .batch import Batch, Comparison, load_batch  # noqa: F401

__all__ = [
    "plan", "Scene", "solve", "run", "compare", "report", "cli", "load_batch", "Batch", "Comparison", "KeyStep", "keyings",
    "Record", "data_dir", "set_data_dir", "__version__", "errors",
]

__version__ = _octamp.version()

PathLike = Union[str, os.PathLike]
Keying = Callable[[KeyStep], Union[str, Sequence[Optional[str]]]]


class Record(dict):
    """A report read from octamp's JSON: a dict whose keys are also attributes (``r.solved``)."""

    def __getattr__(self, name):
        try:
            return self[name]
        except KeyError:
            raise AttributeError(name) from None

    def __dir__(self):
        return list(self.keys()) + list(super().__dir__())


def _find_data() -> None:
    # share/octamp beside the package: <build>/python/octamp -> <build>/share/octamp,
    # <prefix>/lib/python3/dist-packages/octamp -> <prefix>/share/octamp
    if os.environ.get("OCTAMP_DATA_DIR"):
        return
    folder = Path(_octamp.__file__).resolve().parent  # the extension: the package files may be links
    for _ in range(5):
        folder = folder.parent
        candidate = folder / "share" / "octamp"
        if (candidate / "models").is_dir() and (candidate / "scenarios").is_dir():
            _octamp.set_data_dir(str(candidate))
            return


_find_data()


def data_dir() -> tuple:
    """(folder, how it was found) of the models/ and scenarios/ octamp reads."""
    return _octamp.data_dir()


def set_data_dir(folder: PathLike) -> None:
    """Reads models/ and scenarios/ from ``folder`` from now on (``octamp --data-dir``)."""
    _octamp.set_data_dir(os.fspath(folder))


def cli(*args: str, echo: bool = True, keying: Optional[Keying] = None, keying_name: str = "") -> str:
    """Runs ``octamp ARGS…`` in this process and returns what it printed on stdout.

    Any command of the command line (``cli("disturb", "--task", "stacking", "--runs", "1")``).
    ``echo`` also shows its output as it comes. Raises the :mod:`octamp.errors` class of its exit
    code, with what it printed on stderr as the message.
    """
    code, out, err = _octamp.command([os.fspath(a) if isinstance(a, os.PathLike) else str(a) for a in args],
                                     keying, keying_name, echo)
    if code != 0:
        raise errors.for_exit_code(code, err.strip() or f"octamp {args[0] if args else ''} ended with exit code {code}")
    if err and not echo:
        sys.stderr.write(err)
    return out


def _settings(settings: Optional[Mapping[str, object]]) -> list:
    words = []
    for key, value in (settings or {}).items():
        if isinstance(value, bool):
            value = int(value)
        words += ["--set", f"{key}={value}"]
    return words


def keyings() -> Dict[str, str]:
    """The built-in keyings (``mode=`` and ``modes=``), each with what its key is made of."""
    return dict(_octamp.builtin_keyings())


def _keying_mode(keying: Optional[Keying], mode: Optional[str]) -> str:
    if keying is None:
        return mode or "ac"
    name = mode or getattr(keying, "__name__", "") or "custom"
    if _octamp.is_builtin_keying(name) or not name.replace("-", "").replace("_", "").isalnum():
        raise UsageError(f"octamp: a keying of one's own needs a mode name of its own (letters, digits, - and _; "
                         f"not a built-in keying's such as ac or sa), got '{name}'", 2)
    return name


def plan(domain: PathLike, problem: PathLike, search: str = "astar", heuristic: Optional[str] = None, *,
         max_expansions: int = 0, time_limit: float = 0.0, max_memory: float = 0.0,
         lmcut_effects: Optional[str] = None) -> Record:
    """Plans a PDDL problem (``octamp plan --json``).

    Returns a :class:`Record`: ``plan`` (the actions, e.g. ``'pick-top whiteb blueb'``), ``length``,
    ``cost``, ``expanded``, ``generated``, ``evaluated``, ``initial_h``, ``facts``, ``actions``,
    ``time_s`` (``parse``, ``ground``, ``search``, ``total``), ``search_memory_bytes``, ``search`` and
    ``heuristic`` (the one used: ``auto`` resolved). ``search``: astar, gbfs or bfs; ``heuristic``:
    auto, hmax, lmcut, ff or blind (default: auto for astar, ff for gbfs).

    Raises :class:`NoPlan` when the problem is proved unsolvable, :class:`LimitReached` when a limit
    ended the search, :class:`BadInput` (file, line and cause) for a malformed file.
    """
    args = ["plan", "--domain", os.fspath(domain), "--problem", os.fspath(problem), "--json", "--search", search]
    if heuristic:
        args += ["--heuristic", heuristic]
    if max_expansions:
        args += ["--max-expansions", str(max_expansions)]
    if time_limit:
        args += ["--time-limit", repr(float(time_limit))]
    if max_memory:
        args += ["--max-memory", repr(float(max_memory))]
    if lmcut_effects:
        args += ["--lmcut-effects", lmcut_effects]
    code, out, err = _octamp.command(args, None, "", False)
    if code != 0:
        raise errors.for_exit_code(code, err.strip())
    if err:
        sys.stderr.write(err)  # the reader's warnings and notes, as the command line shows them
    return json.loads(out, object_hook=Record)


def solve(task: Optional[str] = None, seed: int = 0, *, scenario: Optional[PathLike] = None, mode: Optional[str] = None,
          db: Optional[PathLike] = None, teacher: bool = True, teacher_seed: Optional[int] = None,
          perturb: Iterable[str] = (), settings: Optional[Mapping[str, object]] = None, max_replans: int = 3,
          snapshots: Optional[PathLike] = None, frames: Optional[PathLike] = None, fps: Optional[float] = None,
          trace: Optional[PathLike] = None, keying: Optional[Keying] = None) -> Record:
    """Realises, plans and executes one seeded problem through action contexts (``octamp solve --json``).

    ``mode``: ac (the paper's action contexts) or sa (the action alone); with ``keying`` (a
    callable given a :class:`KeyStep`, returning a key) the name of that keying (default: the
    callable's name). ``db``: a schema database file kept across calls (default: a fresh one in
    memory). ``teacher=False``: an unknown context raises :class:`MissingDemonstration`.
    ``perturb``: pushes, slides and knocks (``'redc:move=0.04,0:0.5@near=0.2'``, see
    ``octamp solve --help``); ``settings``: experiment parameters (``{'loop.avoid_refused': 0}``,
    as ``--set``).

    Returns the report as a :class:`Record`, the fields of ``--json``: ``solved``, ``end``,
    ``actions`` (each with ``action``, ``key``, ``demonstrated``, ``outcome``, ``cause`` …), ``plans``,
    ``demonstrations``, ``failures``, ``replans``, ``sim_seconds`` … A problem whose execution did
    not reach the goal is a report with ``solved`` False, not an error.
    """
    if (task is None) == (scenario is None):
        raise UsageError("octamp.solve: give task or scenario (one of them)", 2)
    mode = _keying_mode(keying, mode)
    args = ["solve", "--seed", str(seed), "--mode", mode, "--teacher", "on" if teacher else "off",
            "--max-replans", str(max_replans), "--json"]
    args += ["--task", task] if task is not None else ["--scenario", os.fspath(scenario)]
    if db is not None:
        args += ["--db", os.fspath(db)]
    if teacher_seed is not None:
        args += ["--teacher-seed", str(teacher_seed)]
    for p in perturb:
        args += ["--perturb", p]
    for option, value in (("--snapshots", snapshots), ("--frames", frames), ("--trace", trace)):
        if value is not None:
            args += [option, os.fspath(value)]
    if fps is not None:
        args += ["--fps", repr(float(fps))]
    args += _settings(settings)
    code, out, err = _octamp.command(args, keying, mode, False)
    if code not in (0, 5):  # 5: executed without reaching the goal, which the report says
        raise errors.for_exit_code(code, err.strip())
    return json.loads(out, object_hook=Record)


def run(task: Optional[str] = None, *, runs: int = 10, problems: int = 50, seed: int = 1, mode: Optional[str] = None,
        out: Optional[PathLike] = None, jobs: Optional[int] = None, resume: bool = False, max_replans: int = 3,
        snapshots: int = 0, shard: Optional[str] = None, settings: Optional[Mapping[str, object]] = None,
        scenario: Optional[PathLike] = None, keying: Optional[Keying] = None, echo: bool = True) -> Path:
    """Runs an experiment batch (``octamp run``) and returns its folder (read it with :func:`load_batch`).

    ``runs`` sequences of ``problems`` seeded problems, each sequence from an empty schema
    database, over ``jobs`` processes (default: the cores). With ``keying`` (see :func:`solve`) the
    schemata are keyed by that callable, and the runs execute in this process one after another.
    ``echo`` shows the progress and the summary as the command line does.
    """
    if task is None and scenario is None:
        raise UsageError("octamp.run: give task or scenario", 2)
    mode = _keying_mode(keying, mode)
    if out is None:
        if task is None:
            raise UsageError("octamp.run: give out= with a scenario", 2)
        out = Path("results") / f"{task}-{mode}"
    args = ["run", "--runs", str(runs), "--problems", str(problems), "--seed", str(seed), "--mode", mode,
            "--out", os.fspath(out), "--max-replans", str(max_replans), "--snapshots", str(snapshots)]
    if task is not None:
        args += ["--task", task]
    if scenario is not None:
        args += ["--scenario", os.fspath(scenario)]
    if jobs is not None:
        args += ["--jobs", str(jobs)]
    if resume:
        args.append("--resume")
    if shard is not None:
        args += ["--shard", shard]
    args += _settings(settings)
    cli(*args, echo=echo, keying=keying, keying_name=mode)
    return Path(out)


def report(folder: PathLike, *, out: Optional[PathLike] = None, jobs: Optional[int] = None, videos: bool = True,
           echo: bool = True) -> Path:
    """Writes the HTML page of a batch or comparison folder (``octamp report``) and returns its file.

    Every problem with a failure is replayed from the database it started from (over ``jobs``
    processes) for its contact sheet and a video of each failed action.
    """
    args = ["report", os.fspath(folder)]
    if out is not None:
        args += ["--out", os.fspath(out)]
    if jobs is not None:
        args += ["--jobs", str(jobs)]
    if not videos:
        args.append("--no-videos")
    cli(*args, echo=echo)
    return (Path(out) if out is not None else Path(folder) / "report") / "index.html"


def compare(task: Optional[str] = None, *, scenario: Optional[PathLike] = None, modes: Sequence[str] = ("sa", "ac"),
            loop: str = "octamp", runs: int = 1, problems: int = 30, seed: int = 1, out: Optional[PathLike] = None,
            jobs: Optional[int] = None, resume: bool = False, max_replans: int = 3,
            settings: Optional[Mapping[str, object]] = None, keying: Optional[Keying] = None, echo: bool = True) -> Path:
    """Keyings against each other on the same problems (``octamp compare``, paper Table III);
    returns the folder.

    ``modes``: the keyings, one row each (built-in names, :func:`keyings`, or the name of
    ``keying``, a callable as for :func:`solve`); ``loop``: ``octamp``, ``paper`` (the paper's own
    loop) or ``both``. The folder holds one batch folder per keying (``sa/``, ``ac/``, …;
    ``sa-paper-loop/`` … with both loops), ``table3.csv``, ``causes.csv`` and the figures;
    :func:`load_batch` reads it as a :class:`Comparison`.
    """
    name = _keying_mode(keying, None) if keying is not None else None
    if task is None and scenario is None:
        task = "pouring"
    if out is None:
        if task is None:
            raise UsageError("octamp.compare: give out= with a scenario", 2)
        out = Path("results") / f"compare-{task}"
    out = Path(out)
    args = ["compare", "--modes", ",".join(modes), "--loop", loop, "--runs", str(runs), "--problems", str(problems),
            "--seed", str(seed), "--out", os.fspath(out), "--max-replans", str(max_replans)]
    if task is not None:
        args += ["--task", task]
    if scenario is not None:
        args += ["--scenario", os.fspath(scenario)]
    if jobs is not None:
        args += ["--jobs", str(jobs)]
    if resume:
        args.append("--resume")
    args += _settings(settings)
    cli(*args, echo=echo, keying=keying, keying_name=name or "")
    return out
