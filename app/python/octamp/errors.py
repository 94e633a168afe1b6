"""The errors octamp raises: one class per exit-code class of the command line.

Every error carries the message the command line prints and its exit code (``.exit_code``),
so ``except octamp.NoPlan`` in Python is ``[ $? -eq 12 ]`` in a shell script.
"""


class Error(Exception):
    """An octamp command ended with an exit code other than 0."""

    def __init__(self, message: str, exit_code: int = 1):
        super().__init__(message)
        self.message = message
        self.exit_code = exit_code


class InternalError(Error):
    """Exit 1: a fault of octamp itself."""


class UsageError(Error):
    """Exit 2: a bad option value or a folder that cannot take the batch."""


class SceneMismatch(Error):
    """Exit 3: the settled scene is not the intended symbolic state."""


class SimulationDiverged(Error):
    """Exit 4: the physics diverged."""


class ExecutionFailed(Error):
    """Exit 5: a plan was found but its execution did not reach the goal."""


class MissingDemonstration(Error):
    """Exit 6: an action context with no stored schema while the teacher is off."""


class OutputError(Error):
    """Exit 7: results could not be written (disk full, unwritable folder)."""


class Busy(Error):
    """Exit 8: the batch folder or schema database is in use by another octamp process."""


class NoPlan(Error):
    """Exit 12: the problem is proved unsolvable."""


class LimitReached(Error):
    """Exit 23: a node, time or memory limit ended the search."""


class BadInput(Error):
    """Exit 31: a malformed or inconsistent input file (PDDL, scenario, database)."""


BY_EXIT_CODE = {
    1: InternalError,
    2: UsageError,
    3: SceneMismatch,
    4: SimulationDiverged,
    5: ExecutionFailed,
    6: MissingDemonstration,
    7: OutputError,
    8: Busy,
    12: NoPlan,
    23: LimitReached,
    31: BadInput,
}


def for_exit_code(code: int, message: str) -> Error:
    """The error of a command that ended with ``code``, carrying ``message``."""
    return BY_EXIT_CODE.get(code, InternalError)(message, code)
