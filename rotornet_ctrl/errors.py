"""Exceptions shared across the package.

Bad input raises the built-in :class:`ValueError` (naming the parameter, its value
and what is allowed).  A computation that was given valid input but could not be
carried out (a solver that did not converge, an event that ends a trajectory
before the quantity asked for exists) raises :class:`ComputationError`, which says
why.  The command line maps the first to exit code 2 and the second to 1.
A result that is computed but rests on a doubtful input is a warning
(:class:`OffEquilibriumWarning`).
"""

__all__ = ["ComputationError", "RotornetWarning", "OffEquilibriumWarning"]


class ComputationError(RuntimeError):
    """A valid computation failed; the message says why (never a silent NaN)."""


class RotornetWarning(UserWarning):
    """A result computed, with a caveat the user must see (the CLI prints it, one line)."""


class OffEquilibriumWarning(RotornetWarning, RuntimeWarning):
    """A flight condition is not a steady state of the model (the message says which
    residual and how large); for the rigid-tilt net its second-order form is ill-defined."""
