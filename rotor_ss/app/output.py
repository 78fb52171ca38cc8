"""Output written whole or not at all (``rotor-ss`` figures, ``rotor-ss reproduce``)."""

from __future__ import annotations

import os
import pathlib
import shutil
import tempfile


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


class AtomicDirectory:
    """Write files into a temporary directory beside ``directory``; move them in when the block succeeds.

    ``with AtomicDirectory(path) as out: save(out.path("a.png"))``: if the block raises, nothing is moved
    (and the temporary directory is removed), so a failed job leaves no half-written output. Files of the
    same names already in ``directory`` are replaced; others are left alone.
    """

    def __init__(self, directory):
        self.final = pathlib.Path(directory)
        self.tmp = None

    def __enter__(self):
        parent = self.final.parent
        parent.mkdir(parents=True, exist_ok=True)
        self.tmp = pathlib.Path(tempfile.mkdtemp(prefix=".rotor_ss_", dir=parent))
        return self

    def path(self, name):
        """Where to write the file ``name`` (inside the temporary directory)."""
        return self.tmp / name

    def __exit__(self, exc_type, exc, tb):
        try:
            if exc_type is None:
                self.final.mkdir(parents=True, exist_ok=True)
                for f in sorted(self.tmp.iterdir()):
                    os.replace(f, self.final / f.name)
        finally:
            shutil.rmtree(self.tmp, ignore_errors=True)
        return False
