"""Files and paths: atomic writes, destination checks before computing, safe names, reads.

One place for the file handling of every writer in the package (report sections,
entry histories, gains files, boundary tables, the net-table cache):

* :func:`atomic_write` writes to a temporary file in the destination folder, flushes
  and fsyncs it, and :func:`os.replace` s it into place; on any failure (a full disk,
  an interrupt) the temporary file is removed and the previous file is untouched.
  A reader therefore sees either the old file or the complete new one, never a
  truncated CSV that looks complete or a gains file that is no longer valid TOML.
* :func:`check_output_dir` and :func:`check_output_file` check a destination before
  the work starts (empty path, an existing file where a folder is asked, a missing
  parent, a folder that cannot be written, a file of another kind in the way), so
  that a bad ``--out`` costs no computation.  Writability is probed by creating and
  removing a temporary file (``os.access`` says yes to root on a read-only mount).
* :func:`safe_name` turns user text (a case name) into one file-name component, so
  that ``name = "../../x"`` cannot write outside the output folder.
* :func:`read_bytes` / :func:`read_text` turn the ways a file can be unreadable
  (missing, a directory, no permission, empty, not UTF-8, too large) into a
  ValueError with one line naming the file.

Write failures after the checks (a disk that fills during the write) raise
:class:`~rotornet_ctrl.errors.ComputationError` (exit 1): the input was valid.
"""

import contextlib
import errno
import json
import os
import re
import tempfile
import tomllib
from pathlib import Path

from rotornet_ctrl.errors import ComputationError

__all__ = ["atomic_write", "check_output_dir", "check_output_file", "ensure_dir",
           "safe_name", "inside", "read_bytes", "read_text", "looks_like", "MAX_READ_BYTES"]

#: Largest input file read (bytes): case and gains files are a few kB.
MAX_READ_BYTES = 1_000_000

_TMP_PREFIX = ".rotornet-tmp-"


def _umask():
    mask = os.umask(0)
    os.umask(mask)
    return mask


def _fsync_dir(folder):
    # make the rename itself durable; not every file system allows opening a folder
    try:
        fd = os.open(folder, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


@contextlib.contextmanager
def atomic_write(path, binary=False, newline=None, encoding="utf-8"):
    """Open a temporary file beside ``path``; on a clean exit, move it onto ``path``.

    Parameters
    ----------
    path : str or pathlib.Path
        Destination file; its folder must exist.
    binary : bool, optional
        Yield a binary file object (default text).
    newline : str, optional
        Passed to :func:`open` for text files (``""`` for :mod:`csv`).
    encoding : str, optional
        Text encoding (default UTF-8).

    Yields
    ------
    file object
        Write the content to it.

    Raises
    ------
    ComputationError
        If the file system refuses the write (full, read-only, ...); the previous
        ``path`` is left as it was and no temporary file remains.
    """
    path = Path(path)
    folder = path.parent
    try:
        fd, tmp = tempfile.mkstemp(dir=folder, prefix=_TMP_PREFIX + path.name + ".")
    except OSError as exc:
        raise ComputationError(f"cannot write {str(path)!r}: {exc.strerror or exc}") from None
    ok = False
    try:
        os.fchmod(fd, 0o666 & ~_umask())
        mode = "wb" if binary else "w"
        kw = {} if binary else {"newline": newline, "encoding": encoding}
        with os.fdopen(fd, mode, **kw) as fh:
            yield fh
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
        ok = True
    except OSError as exc:
        raise ComputationError(f"cannot write {str(path)!r}: {exc.strerror or exc} "
                               "(the previous file, if any, is unchanged)") from None
    finally:
        if not ok:
            with contextlib.suppress(OSError):
                os.unlink(tmp)
    _fsync_dir(folder)


def _where(option, path):
    return f"{option} = {str(path)[:80]!r}"


def _probe_writable(folder, option, path):
    """Create and remove a temporary file in ``folder``; ValueError if that fails."""
    try:
        fd, tmp = tempfile.mkstemp(dir=folder, prefix=_TMP_PREFIX + "probe.")
    except OSError as exc:
        why = {errno.EROFS: "is on a read-only file system", errno.EACCES: "is not writable",
               errno.EPERM: "is not writable", errno.ENOSPC: "is on a full device"}
        raise ValueError(f"{_where(option, path)}: the folder {str(folder)[:80]!r} "
                         + why.get(exc.errno, f"cannot be written ({exc.strerror or exc})")) \
            from None
    os.close(fd)
    with contextlib.suppress(OSError):
        os.unlink(tmp)


def _nonempty(path, option):
    if path is None or str(path).strip() == "":
        raise ValueError(f"{option} = '' is empty; give a path")
    if "\x00" in str(path):
        raise ValueError(f"{option}: a path may not contain a NUL character")
    return Path(path)


def check_output_dir(path, option="--out"):
    """Check that ``path`` can be an output folder; do not create it.

    Allowed: an existing writable folder, or a missing folder whose parent exists and
    is writable (only the last level is created, by :func:`ensure_dir`).

    Parameters
    ----------
    path : str or pathlib.Path
        The folder.
    option : str, optional
        Name used in the message (the CLI option or the parameter).

    Returns
    -------
    pathlib.Path

    Raises
    ------
    ValueError
        Empty path, an existing non-folder, a missing parent, an unwritable folder.
    """
    p = _nonempty(path, option)
    if p.exists():
        if not p.is_dir():
            raise ValueError(f"{_where(option, path)} is an existing file, not a folder")
        _probe_writable(p, option, path)
        return p
    parent = p.parent if str(p.parent) else Path(".")
    if not parent.is_dir():
        raise ValueError(f"{_where(option, path)}: the parent folder {str(parent)[:80]!r} "
                         "does not exist")
    _probe_writable(parent, option, path)
    return p


def ensure_dir(path, option="--out"):
    """Check (:func:`check_output_dir`) and create the output folder; return it."""
    p = check_output_dir(path, option)
    try:
        p.mkdir(exist_ok=True)
    except OSError as exc:
        raise ValueError(f"{_where(option, path)}: cannot create the folder "
                         f"({exc.strerror or exc})") from None
    return p


def looks_like(path, kind):
    """Whether the existing file ``path`` is an output of ``kind`` (so it may be replaced).

    Parameters
    ----------
    path : pathlib.Path
        An existing file.
    kind : str or callable
        ``"png"``, ``"json"``, ``"csv"``, ``"toml"``, or a predicate taking the
        file's bytes.
    """
    try:
        data = Path(path).read_bytes()[:MAX_READ_BYTES]
    except OSError:
        return False
    if callable(kind):
        return bool(kind(data))
    if kind == "png":
        return data.startswith(b"\x89PNG\r\n\x1a\n")
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError:
        return False
    if kind == "json":
        try:
            return isinstance(json.loads(text), dict)
        except ValueError:
            return False
    if kind == "csv":
        first = text.split("\n", 1)[0]
        return "," in first
    if kind == "toml":
        try:
            tomllib.loads(text)
        except tomllib.TOMLDecodeError:
            return False
        return True
    raise ValueError(f"kind = {kind!r} is not one of png, json, csv, toml or a predicate")


def check_output_file(path, option="--out", kind=None, force=False):
    """Check that ``path`` can be written as an output file, before computing it.

    Parameters
    ----------
    path : str or pathlib.Path
        The file.
    option : str, optional
        Name used in the message.
    kind : str or callable, optional
        What the file will be (see :func:`looks_like`); an existing file that is not
        of this kind is refused unless ``force``.
    force : bool, optional
        Replace an existing file of another kind.

    Returns
    -------
    pathlib.Path

    Raises
    ------
    ValueError
        Empty path, a folder, a missing parent, an unwritable folder, or an existing
        file of another kind (without ``force``).
    """
    p = _nonempty(path, option)
    if p.is_dir():
        raise ValueError(f"{_where(option, path)} is a folder; give a file name")
    parent = p.parent if str(p.parent) else Path(".")
    if not parent.is_dir():
        raise ValueError(f"{_where(option, path)}: the parent folder {str(parent)[:80]!r} "
                         "does not exist")
    if p.exists() and not p.is_file():
        raise ValueError(f"{_where(option, path)} exists and is not a regular file")
    if p.exists() and kind is not None and not force and not looks_like(p, kind):
        what = kind if isinstance(kind, str) else "output"
        raise ValueError(f"{_where(option, path)} exists and is not a {what} file written "
                         "by rotornet; refusing to overwrite it (use --force)")
    _probe_writable(parent, option, path)
    return p


_UNSAFE = re.compile(r"[^A-Za-z0-9._+-]+")


def safe_name(text, fallback="case", max_len=100):
    """Turn user text into one safe file-name component.

    Every run of characters other than letters, digits, ``. _ + -`` becomes ``_``
    (so no path separator survives), leading dots are dropped (no ``..`` and no
    hidden files) and the result is cut to ``max_len`` characters.

    Examples
    --------
    >>> safe_name("../../x"), safe_name("/etc/passwd"), safe_name("cr247-fig17")
    ('_.._x', 'etc_passwd', 'cr247-fig17')
    >>> safe_name("..")
    'case'
    """
    s = _UNSAFE.sub("_", str(text)).lstrip(".")
    if s.startswith("_") and str(text).startswith("/"):
        s = s.lstrip("_")
    s = s[:max_len]
    return s if s.strip("._") else fallback


def inside(folder, name):
    """Return ``folder / name`` after checking it stays inside ``folder`` (ValueError if not)."""
    folder = Path(folder)
    p = folder / name
    if not p.resolve().is_relative_to(folder.resolve()) or p.resolve() == folder.resolve():
        raise ValueError(f"file name {str(name)[:80]!r} leaves the output folder "
                         f"{str(folder)[:80]!r}")
    return p


def read_bytes(path, what="file", max_bytes=MAX_READ_BYTES):
    """Read a small input file; ValueError with one line for every way that fails.

    Parameters
    ----------
    path : str or pathlib.Path
        The file.
    what : str, optional
        How the message names it (``"gains file"``, ``"case"``).
    max_bytes : int, optional
        Refuse larger files (input files here are a few kB).

    Returns
    -------
    bytes
    """
    p = _nonempty(path, what)
    where = f"{what} = {str(path)[:80]!r}"
    try:
        with open(p, "rb") as fh:
            data = fh.read(max_bytes + 1)
    except FileNotFoundError:
        raise ValueError(f"{where} does not exist") from None
    except IsADirectoryError:
        raise ValueError(f"{where} is a folder, not a file") from None
    except PermissionError:
        raise ValueError(f"{where} cannot be read (permission denied)") from None
    except OSError as exc:
        raise ValueError(f"{where} cannot be read ({exc.strerror or exc})") from None
    if not data:
        raise ValueError(f"{where} is empty")
    if len(data) > max_bytes:
        raise ValueError(f"{where} is larger than {max_bytes} bytes")
    return data


def read_text(path, what="file", max_bytes=MAX_READ_BYTES):
    """Read a small UTF-8 input file (see :func:`read_bytes`); ValueError if not UTF-8."""
    data = read_bytes(path, what, max_bytes)
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ValueError(f"{what} = {str(path)[:80]!r} is not UTF-8 text "
                         f"(byte {exc.start})") from None
