"""Errors aerorep reports to its user.

Every problem with what a user gave us (a vehicle file, a motor file, a value
out of a method's range) is raised as an :class:`AerorepError` subclass whose
message says where (file, line, key path), what is wrong and what is expected.
The CLI prints the message and exits with code 2; anything else is a bug in
aerorep and exits with code 1.
"""

from __future__ import annotations

from pathlib import Path


class AerorepError(Exception):
    """Base class of the errors aerorep reports to the user (exit code 2)."""


class InputError(AerorepError):
    """Bad input: a vehicle, motor or data file, or an argument.

    Parameters
    ----------
    problem : str
        What is wrong, in a sentence ("must be positive, got -0.1 m").
    file : str or Path, optional
        The file the input came from.
    key : str, optional
        Key path inside the file, e.g. ``fins[0].span``.
    line : int, optional
        1-based line number in the file.
    expected : str, optional
        What would be accepted ("a length such as 0.11 m").
    """

    def __init__(
        self,
        problem: str,
        *,
        file: str | Path | None = None,
        key: str | None = None,
        line: int | None = None,
        expected: str | None = None,
    ) -> None:
        self.problem = problem
        self.file = None if file is None else str(file)
        self.key = key
        self.line = line
        self.expected = expected
        super().__init__(self._format())

    def __reduce__(self):  # pickled whole (key path and all) from a worker process
        return (_rebuild_input_error, (type(self), self.problem, self.file, self.key,
                                       self.line, self.expected))

    def _format(self) -> str:
        where = ""
        if self.file:
            where = self.file
            if self.line is not None:
                where += f":{self.line}"
        parts = []
        if where:
            parts.append(where)
        if self.key:
            parts.append(self.key)
        head = ": ".join(parts)
        message = f"{head}: {self.problem}" if head else self.problem
        if self.expected:
            message += f" (expected {self.expected})"
        return message


def _rebuild_input_error(cls, problem, file, key, line, expected):
    return cls(problem, file=file, key=key, line=line, expected=expected)


class MultistageFileError(InputError):
    """A ``stages:`` file given where one vehicle is read: the loaders that take both
    (:func:`aerorep.load`, the CLI's) read it as a stack instead."""


class MotorFileError(InputError):
    """A motor file (RASP ``.eng``) that cannot be read."""


class OutOfRangeError(AerorepError):
    """A model was asked for a value outside the range where it is defined."""
