"""Exceptions shared across the package.

Bad input raises the built-in :class:`ValueError` (naming the parameter, its value
and what is allowed).  A computation that was given valid input but could not be
carried out (a solver that did not converge, an event that ends a trajectory
before the quantity asked for exists) raises :class:`ComputationError`, which says
why.  The command line maps the first to exit code 2 and the second to 1.
"""

__all__ = ["ComputationError", "RotornetWarning"]


class ComputationError(RuntimeError):
    """A valid computation failed; the message says why (never a silent NaN)."""


class RotornetWarning(UserWarning):
    """A result computed, with a caveat the user must see (the CLI prints it, one line)."""
