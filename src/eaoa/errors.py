"""The exception hierarchy of eaoa.

`UserInputError` and its subclasses are the user's mistakes (a bad scenario, frame, path or
export request): the CLI prints their message on one line and exits with code 2. So does an
`InfeasibleError` (the scenario admits no plan by a method: every cell blocked, no way past a
fence), prefixed "no plan:". Everything else that escapes is an internal error (exit code 1).
"""

from __future__ import annotations

__all__ = [
    "NO_PLAN",
    "EaoaError",
    "ExportError",
    "FrameError",
    "InfeasibleError",
    "PathFileError",
    "ScenarioError",
    "StorageError",
    "UserInputError",
]


class EaoaError(Exception):
    """Base class of every error raised by eaoa."""


class UserInputError(EaoaError, ValueError):
    """The input given by the user is wrong; the message names what and why (exit code 2)."""


class ScenarioError(UserInputError):
    """A scenario file or value is invalid; the message names the key and the problem."""


class FrameError(UserInputError):
    """A frontal frame (image, array, dimensions, drone position) is invalid."""


class PathFileError(UserInputError):
    """A path file (CSV of waypoints) cannot be read or is malformed."""


class ExportError(UserInputError):
    """A mission cannot be exported as asked (unknown format, no geographic origin...)."""


class StorageError(UserInputError):
    """The disk refused a write (full, over a quota, read-only): one line naming the file and
    what stays readable; exit code 2 like a user's mistake (the user frees space or picks
    another folder, nothing is wrong with the program)."""


class InfeasibleError(EaoaError):
    """A search found no admissible solution (e.g. no free window in a frontal frame)."""


#: How the one-line report of an `InfeasibleError` begins, in the CLI and in a batch's table.
NO_PLAN = "no plan: "
