"""The ``rotornet`` command line.

A thin layer over the library.  Each subcommand lives in its own module
``rotornet_ctrl/cli/cmd_<name>.py`` that defines::

    COMMAND = "name"            # the subcommand word
    HELP = "one line"           # shown by ``rotornet --help``
    def add_arguments(parser)   # argparse set-up
    def run(args) -> int        # does the work, returns the exit code

and is found automatically.

Exit status (the contract scripts can rely on; README "Exit status"):

  0    computed.
  1    valid input whose computation failed or left the model's range (the line
       says which quantity and why): ComputationError, a non-finite result.
  2    input invalid by itself (a value, unit, key, file or path), found before
       any computation: ValueError, argparse usage errors.
  3    computed, but the result violates a limit or is unstable (the convention
       for commands that give a verdict, when asked to fail on it).
  130  interrupted (Ctrl-C).
  141  stdout closed by the reader (``rotornet net --json | head -c 100``):
       nothing more is written, no message (128 + SIGPIPE, as a shell reports it).

On any error exactly one line goes to stderr and nothing to stdout (the output is
held until the command ends, and checked for non-finite numbers); never a
traceback.  Library warnings (numpy, pint, Python) are captured and not shown;
rotornet_ctrl's own warnings are shown one line each after a successful run.
"""

import argparse
import importlib
import io
import os
import pkgutil
import re
import sys
import warnings

import numpy as np

from rotornet_ctrl import __version__
from rotornet_ctrl import _validate as v
from rotornet_ctrl.cli._common import (EXIT_BROKEN_PIPE, EXIT_FAILED, EXIT_INTERRUPTED,
                                       EXIT_INVALID, EXIT_OK, EXIT_VERDICT)
from rotornet_ctrl.errors import ComputationError, RotornetWarning

__all__ = ["main", "build_parser"]


class _Parser(argparse.ArgumentParser):
    """argparse that reports usage errors in one line with exit code 2."""

    def error(self, message):
        raise _UsageError(f"{self.prog}: {message}")

    def _get_values(self, action, arg_strings):
        # Python 3.11's argparse drops a "--" value ("--cg-height=--") and hands the
        # command an empty list instead of refusing; refuse it here.
        if action.option_strings and action.nargs is None and arg_strings == ["--"]:
            raise argparse.ArgumentError(action, "expected one argument, got '--'")
        return super()._get_values(action, arg_strings)

    def _check_value(self, action, value):
        # argparse's own message echoes the whole value; cut it (a 100 kB argument)
        if action.choices is not None and value not in action.choices:
            allowed = ", ".join(repr(c) for c in action.choices)
            raise argparse.ArgumentError(
                action, f"invalid choice: {v.echo(value)} (choose from {allowed})")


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
    parser = _Parser(prog="rotornet", description=__doc__.splitlines()[0],
                     epilog=_EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--version", action="version", version=f"rotornet_ctrl {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    for mod in _command_modules():
        p = sub.add_parser(mod.COMMAND, help=mod.HELP, description=mod.HELP)
        mod.add_arguments(p)
        p.set_defaults(_run=mod.run)
    return parser


_EPILOG = "Exit status:" + __doc__.split('"Exit status"):', 1)[1]

#: Longest command-line argument accepted (a path may be long; a value is at most
#: rotornet_ctrl.units.MAX_QUANTITY_CHARS).
MAX_ARGUMENT_CHARS = 4096
#: Longest error line written to stderr.
MAX_MESSAGE_CHARS = 500


def _one_line(message):
    """Make ``message`` one printable line of bounded length."""
    text = " ".join(str(message).split("\n"))
    text = "".join(ch if ch.isprintable() else repr(ch)[1:-1] for ch in text)
    if len(text) > MAX_MESSAGE_CHARS:
        text = text[: MAX_MESSAGE_CHARS - 30] + f"... ({len(text)} characters)"
    return text


def _fail(message, code):
    print(_one_line(message), file=sys.stderr)
    return code


def _check_argv(argv):
    for i, a in enumerate(argv):
        if not isinstance(a, str):
            raise _UsageError(f"rotornet: argument {i + 1} is not text: {v.echo(a)}")
        if len(a) > MAX_ARGUMENT_CHARS:
            raise _UsageError(f"rotornet: argument {i + 1} ({v.echo(a)}) is {len(a)} characters "
                              f"long; at most {MAX_ARGUMENT_CHARS} are accepted")


_PACKAGE_DIR = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def _show_own_warnings(caught):
    # rotornet_ctrl's own caveats (RotornetWarning, or a UserWarning raised in the
    # package) are for the user; numpy/pint/Python warnings are not.
    seen = set()
    for w in caught:
        own = issubclass(w.category, RotornetWarning) or (
            w.category is UserWarning
            and os.path.abspath(str(w.filename)).startswith(_PACKAGE_DIR + os.sep))
        if not own:
            continue
        msg = _one_line(f"rotornet: warning: {w.message}")
        if msg not in seen:
            seen.add(msg)
            print(msg, file=sys.stderr)


def _quiet_broken_pipe():
    # https://docs.python.org/3/library/signal.html#note-on-sigpipe: point stdout at devnull so
    # that the interpreter's final flush does not raise again, then exit.
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (AttributeError, OSError, ValueError):  # stdout is not a file (in-process use)
        pass
    return EXIT_BROKEN_PIPE


def main(argv=None):
    """Run the command line; return the exit code (see the module doc for the codes).

    Parameters
    ----------
    argv : list of str, optional
        Arguments without the program name (default: ``sys.argv[1:]``).

    Returns
    -------
    int
        0 computed, 1 computation failed, 2 bad input, 3 verdict (see module doc),
        130 interrupted, 141 stdout closed by the reader.
    """
    argv = sys.argv[1:] if argv is None else list(argv)
    real_stdout = sys.stdout
    state = {"help": False}
    try:
        # stdout is held until the command ends: on an error nothing of a half-printed
        # result reaches the reader, and the text is checked for non-finite numbers.
        held = io.StringIO()
        try:
            sys.stdout = held
            with warnings.catch_warnings(record=True) as caught:
                warnings.simplefilter("always")
                with np.errstate(all="warn"):
                    code = _run(argv, state)
        finally:
            sys.stdout = real_stdout
        text = held.getvalue()
        if code not in (EXIT_OK, EXIT_VERDICT):
            return code  # the one error line is on stderr; the held stdout is dropped
        if not state["help"]:
            bad = _NON_FINITE.search(text)
            if bad:
                line = text[text.rfind("\n", 0, bad.start()) + 1:].split("\n", 1)[0]
                return _fail(f"rotornet: computation failed: a result is not finite "
                             f"({bad.group(0).strip()!r} in {v.echo(line.strip(), 80)})",
                             EXIT_FAILED)
        if code == EXIT_OK:
            _show_own_warnings(caught)
        real_stdout.write(text)
        real_stdout.flush()
        return code
    except BrokenPipeError:
        return _quiet_broken_pipe()
    except KeyboardInterrupt:
        return _fail("rotornet: interrupted", EXIT_INTERRUPTED)


#: A number printed as nan or inf (a word of its own: not "information", "infinite").
_NON_FINITE = re.compile(r"(?<![A-Za-z0-9_.])[-+]?(?:nan|inf(?:inity)?)(?![A-Za-z0-9_])",
                         re.IGNORECASE)


def _run(argv, state):
    try:
        _check_argv(argv)
        parser = build_parser()
        try:
            args = parser.parse_args(argv)
        except SystemExit as exc:  # --help, --version: argparse printed and exits
            state["help"] = True
            return exc.code if isinstance(exc.code, int) else EXIT_INVALID
        if not getattr(args, "_run", None):
            return _fail("rotornet: error: a command is required (rotornet --help lists "
                         "them)", EXIT_INVALID)
        return int(args._run(args) or 0)
    except (BrokenPipeError, KeyboardInterrupt):
        raise
    except _UsageError as exc:
        return _fail(str(exc), EXIT_INVALID)
    except ValueError as exc:
        return _fail(f"rotornet: error: {exc}", EXIT_INVALID)
    except ComputationError as exc:
        return _fail(f"rotornet: computation failed: {exc}", EXIT_FAILED)
    except MemoryError:
        return _fail("rotornet: computation failed: out of memory (a size option too "
                     "large for this machine?)", EXIT_FAILED)
    except RecursionError:
        return _fail("rotornet: computation failed: recursion too deep (input nested too "
                     "deeply?)", EXIT_FAILED)
    except OSError as exc:
        where = f" {exc.filename}" if getattr(exc, "filename", None) else ""
        return _fail(f"rotornet: computation failed: cannot access{where}: "
                     f"{exc.strerror or exc}", EXIT_FAILED)
    except Exception as exc:  # the edge: one line, never a traceback (a bug to report)
        return _fail(f"rotornet: internal error: {type(exc).__name__}: {exc}", EXIT_FAILED)


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
