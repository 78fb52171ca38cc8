"""Output written whole or not at all (``rotor-ss`` figures, ``rotor-ss reproduce``).

A job that fails or is interrupted (an exception, Ctrl-C, SIGTERM or SIGHUP turned into an exception
by the command) leaves nothing behind: no half-written file, no hidden temporary directory, and no
folder that the job created on the way to its output.
"""

from __future__ import annotations

import contextlib
import os
import pathlib
import secrets
import shutil

PREFIX = ".rotor_ss_"          # hidden temporaries beside the output (a test looks for none left)


def check_writable(directory):
    """Refuse, before any work is done, an output directory that cannot be made: a file stands on its path,
    or its nearest existing folder is not writable. Nothing is created.

    Raises
    ------
    NotADirectoryError, PermissionError
        Naming the path (an ``OSError``: the command prints one line and exits with status 2).
    """
    path = pathlib.Path(directory).absolute()
    for part in [path, *path.parents]:
        if part.exists():
            if not part.is_dir():
                raise NotADirectoryError(f"cannot write into {path}: {part} is a file, not a directory")
            if not os.access(part, os.W_OK | os.X_OK):
                raise PermissionError(f"cannot write into {path}: {part} is not writable")
            return path
    return path


def _fresh_name(directory, suffix=""):
    """A hidden name in ``directory`` that nothing holds yet (the caller creates it exclusively)."""
    while True:
        path = directory / f"{PREFIX}{secrets.token_hex(6)}{suffix}"
        if not os.path.lexists(path):
            return path


def _umask():
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def _nearest_existing(path):
    for part in [path, *path.parents]:
        if part.exists():
            return part
    return pathlib.Path(path.anchor or ".")


def _make_parents(directory):
    """Create ``directory`` and its missing parents; returns the folders created, outermost first."""
    missing = []
    for part in [directory, *directory.parents]:
        if part.exists():
            break
        missing.append(part)
    missing.reverse()
    for part in missing:
        part.mkdir()
    return missing


def _remove_created(created):
    """Remove the folders a failed job created (innermost first), where they are still empty."""
    for part in reversed(created):
        with contextlib.suppress(OSError):
            part.rmdir()


class AtomicDirectory:
    """Write files into a temporary directory beside ``directory``; move them in when the block succeeds.

    ``with AtomicDirectory(path) as out: save(out.path("a.png"))``: if the block raises (an interrupt
    included), nothing is moved, the temporary directory is removed, and so are the folders made to hold
    it. A new ``directory`` is moved into place in one step (a rename); into an existing one the files are
    moved one by one and, should a move fail, the ones already moved are taken out again and the files they
    replaced put back. Files of the same names already in ``directory`` are replaced; others are left alone.
    """

    def __init__(self, directory):
        self.final = pathlib.Path(directory)
        self.tmp = None
        self.created = []

    def __enter__(self):
        try:
            self.created = _make_parents(self.final.parent)
            self.tmp = _fresh_name(self.final.parent)        # named before it exists: an interrupt between
            os.mkdir(self.tmp, 0o700)                        # its creation and the block still removes it
        except BaseException:
            if self.tmp is not None:
                shutil.rmtree(self.tmp, ignore_errors=True)
            _remove_created(self.created)
            raise
        return self

    def path(self, name):
        """Where to write the file ``name`` (inside the temporary directory)."""
        return self.tmp / name

    def __exit__(self, exc_type, exc, tb):
        done = False
        try:
            if exc_type is None:
                if not self.final.exists():
                    os.chmod(self.tmp, 0o777 & ~_umask())    # 0700 is for the temporary only
                    os.rename(self.tmp, self.final)          # one step: the whole output or nothing
                else:
                    self._move_into_existing()
                done = True
        finally:
            if self.tmp is not None and self.tmp.exists():
                shutil.rmtree(self.tmp, ignore_errors=True)
            if not done:
                _remove_created(self.created)
        return False

    def _move_into_existing(self):
        backup = self.tmp / (PREFIX + "replaced")
        backup.mkdir()
        moved, saved = [], []
        try:
            for f in sorted(p for p in self.tmp.iterdir() if p != backup):
                target = self.final / f.name
                if target.exists() or target.is_symlink():
                    os.replace(target, backup / f.name)
                    saved.append(f.name)
                os.replace(f, target)
                moved.append(f.name)
        except BaseException:
            for name in moved:                                 # undo: the directory as it was
                with contextlib.suppress(OSError):
                    (self.final / name).unlink()
            for name in saved:
                with contextlib.suppress(OSError):
                    os.replace(backup / name, self.final / name)
            raise


@contextlib.contextmanager
def atomic_file(path):
    """Yield a temporary file name (same suffix) to write ``path`` through; on success the file is moved to
    ``path`` in one step, creating its missing folders only then; on failure nothing is left.

    The temporary file lies in the nearest existing folder on the way to ``path`` (the same file system,
    so the final move is a rename).
    """
    path = pathlib.Path(path)
    home = _nearest_existing(path.parent.absolute())
    tmp = _fresh_name(home, path.suffix)
    created = []
    try:
        os.close(os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600))
        yield tmp
        os.chmod(tmp, 0o666 & ~_umask())                    # 0600 is for the temporary only
        created = _make_parents(path.parent.absolute())
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(OSError):
            tmp.unlink()
        _remove_created(created)
        raise
