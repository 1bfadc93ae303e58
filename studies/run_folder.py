"""A run folder owned by one run: refused when it holds an earlier run (unless asked to clear
it), locked while a run writes it, so that two runs never mix their files."""
from __future__ import annotations

import errno
import fcntl
import os
import shutil
from pathlib import Path

from .params import ParameterError

LOCK_NAME = "run.lock"
RUN_MARKERS = ("run.h5", "summary.json", "run.xdmf", "probes.csv")


class RunFolder:
    """The lock on a run folder (``run.lock``, an flock held while the run lives: the kernel
    drops it when the process dies, so a killed run leaves no stale lock).  ``release`` is
    safe to call twice."""

    def __init__(self, folder: Path, handle: int) -> None:
        self.folder = folder
        self._fd: int | None = handle

    def release(self) -> None:
        if self._fd is None:
            return
        try:
            (self.folder / LOCK_NAME).unlink(missing_ok=True)
        finally:
            os.close(self._fd)
            self._fd = None

    def clear(self, remove_folder: bool = False) -> None:
        """Remove what the run wrote (a refused run leaves the folder as it found it: empty, or
        not there where ``remove_folder``), then release the lock."""
        for p in self.folder.iterdir():
            if p.name != LOCK_NAME:
                shutil.rmtree(p) if p.is_dir() and not p.is_symlink() else p.unlink()
        self.release()
        if remove_folder:
            try:
                self.folder.rmdir()
            except OSError:
                pass

    def __enter__(self) -> "RunFolder":
        return self

    def __exit__(self, *exc: object) -> None:
        self.release()


def holds_run(folder: Path) -> bool:
    """Whether ``folder`` holds (part of) a run's files."""
    return any((folder / name).exists() for name in RUN_MARKERS)


def claim(folder: Path, overwrite: bool = False, resume: bool = False) -> RunFolder:
    """Lock ``folder`` for a new run (created where missing), or for ``resume`` of the run in
    it.  Refused (ParameterError naming ``out``): a path that is a file, a folder another run is
    writing, a folder holding an earlier run unless ``overwrite`` (which clears it first), a
    folder holding other files, a folder this user cannot write."""
    folder = Path(folder)
    if folder.exists() and not folder.is_dir():
        raise ParameterError(f"out: {folder} is a file, not a folder")
    try:
        folder.mkdir(parents=True, exist_ok=True)
        fd = os.open(folder / LOCK_NAME, os.O_RDWR | os.O_CREAT, 0o644)
    except OSError as err:
        raise ParameterError(f"out: cannot write in {folder} ({err.strerror})") from None
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError as err:
        os.close(fd)
        if err.errno in (errno.EWOULDBLOCK, errno.EACCES):
            pid = (folder / LOCK_NAME).read_text().strip() or "?"
            raise ParameterError(f"out: {folder} is in use by a run that is still going (pid {pid}); "
                                 f"wait for it or choose another folder") from None
        raise ParameterError(f"out: cannot lock {folder} ({err.strerror})") from None
    lock = RunFolder(folder, fd)
    try:
        others = [p.name for p in folder.iterdir() if p.name != LOCK_NAME]
        if not resume and others:
            if not holds_run(folder):
                raise ParameterError(f"out: {folder} is not empty and holds no run ({', '.join(sorted(others)[:3])}"
                                     f"{', ...' if len(others) > 3 else ''}); choose an empty or new folder")
            if not overwrite:
                raise ParameterError(f"out: {folder} holds an earlier run; pass --overwrite to clear it first, "
                                     f"or choose another folder")
            for p in folder.iterdir():
                if p.name == LOCK_NAME:
                    continue
                shutil.rmtree(p) if p.is_dir() and not p.is_symlink() else p.unlink()
        os.ftruncate(fd, 0)
        os.write(fd, f"{os.getpid()}\n".encode())
    except BaseException:
        lock.release()
        raise
    return lock
