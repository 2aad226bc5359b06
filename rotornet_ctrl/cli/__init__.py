"""The ``rotornet`` command line.

A thin layer over the library.  Each subcommand lives in its own module
``rotornet_ctrl/cli/cmd_<name>.py`` that defines::

    COMMAND = "name"            # the subcommand word
    HELP = "one line"           # shown by ``rotornet --help``
    def add_arguments(parser)   # argparse set-up
    def run(args) -> int        # does the work, returns the exit code

and is found automatically.  Errors: a ``ValueError`` (bad input) prints one line
on stderr and exits 2; a :class:`~rotornet_ctrl.errors.ComputationError` prints
one line and exits 1.  No traceback either way.
"""

import argparse
import importlib
import pkgutil
import sys

from rotornet_ctrl import __version__
from rotornet_ctrl.errors import ComputationError

__all__ = ["main", "build_parser"]


class _Parser(argparse.ArgumentParser):
    """argparse that reports usage errors in one line with exit code 2."""

    def error(self, message):
        raise _UsageError(f"{self.prog}: {message}")


class _UsageError(Exception):
    pass


def _command_modules():
    import rotornet_ctrl.cli as pkg

    mods = []
    for info in sorted(pkgutil.iter_modules(pkg.__path__), key=lambda i: i.name):
        if info.name.startswith("cmd_"):
            mods.append(importlib.import_module(f"{pkg.__name__}.{info.name}"))
    return mods


def build_parser():
    """Build the argument parser with every subcommand registered."""
    parser = _Parser(prog="rotornet", description=__doc__.splitlines()[0])
    parser.add_argument("--version", action="version", version=f"rotornet_ctrl {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    for mod in _command_modules():
        p = sub.add_parser(mod.COMMAND, help=mod.HELP, description=mod.HELP)
        mod.add_arguments(p)
        p.set_defaults(_run=mod.run)
    return parser


def main(argv=None):
    """Run the command line; return the exit code.

    Parameters
    ----------
    argv : list of str, optional
        Arguments without the program name (default: ``sys.argv[1:]``).

    Returns
    -------
    int
        0 on success, 1 for a failed computation, 2 for bad input.
    """
    try:
        parser = build_parser()
        args = parser.parse_args(argv)
        if not getattr(args, "_run", None):
            parser.print_help(sys.stderr)
            return 2
        return int(args._run(args) or 0)
    except _UsageError as exc:
        print(str(exc), file=sys.stderr)
        return 2
    except ValueError as exc:
        print(f"rotornet: error: {exc}", file=sys.stderr)
        return 2
    except ComputationError as exc:
        print(f"rotornet: computation failed: {exc}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("rotornet: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
