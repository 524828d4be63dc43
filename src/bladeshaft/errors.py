"""Exceptions and warnings of bladeshaft: one vocabulary, subclassing builtins.

Every failure the package expects raises a :class:`BladeshaftError`, which the command
line turns into a one-line message (no traceback):

- :class:`ModelError` (also a ``ValueError``): invalid input; the message names the field
  and what is expected.
- :class:`SolverError` (also a ``RuntimeError``): a numerical step could not deliver a
  trustworthy result for valid input (a singular or indefinite matrix, an eigensolver that
  did not converge); the message says which step and why.

:class:`BladeshaftWarning` marks a numerical policy or a fallback the user should know
about; it is never silent and the test suite turns it into an error.
"""

from __future__ import annotations

__all__ = ["BladeshaftError", "ModelError", "SolverError", "BladeshaftWarning"]


class BladeshaftError(Exception):
    """Base class of every error bladeshaft raises on purpose."""


class ModelError(BladeshaftError, ValueError):
    """Invalid model input: the message names the field and what is expected."""


class SolverError(BladeshaftError, RuntimeError):
    """A numerical step failed on valid input: the message names the step and the cause."""


class BladeshaftWarning(UserWarning):
    """A numerical policy or fallback the user should know about (never silent)."""
