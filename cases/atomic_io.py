"""Atomic writes: a result file appears whole or not at all, with the permissions any file the
user creates gets (0666 less the umask, usually 0644), not the 0600 of a temporary file."""

from __future__ import annotations

import os
import shutil
import tempfile
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path

from cases.errors import CaseError


def _current_umask() -> int:
    """The process umask, read from /proc on Linux (setting it to learn it is not thread-safe)."""
    try:
        for line in Path("/proc/self/status").read_text(encoding="ascii").splitlines():
            if line.startswith("Umask:"):
                return int(line.split()[1], 8)
    except (OSError, ValueError):
        pass
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def user_file_mode() -> int:
    """The mode ``open()`` gives a new file: 0o666 & ~umask."""
    return 0o666 & ~_current_umask()


@contextmanager
def atomic_path(target: Path | str) -> Iterator[Path]:
    """Yield a temporary path beside ``target``; rename it onto ``target`` only on success.

    The temporary file keeps the target's suffix (numpy and matplotlib choose formats by it) and
    gets ``user_file_mode()`` before the rename (a writer that replaces it keeps that mode too, as
    it creates its file with the same umask). On any exception the temporary file is removed and
    ``target`` is left untouched.
    """
    target = Path(target)
    target.parent.mkdir(parents=True, exist_ok=True)
    handle, temporary = tempfile.mkstemp(
        prefix=f".{target.stem}.", suffix=f".tmp{target.suffix}", dir=target.parent
    )
    os.fchmod(handle, user_file_mode())
    os.close(handle)
    temporary_path = Path(temporary)
    try:
        yield temporary_path
        os.replace(temporary_path, target)
    finally:
        if temporary_path.exists():
            temporary_path.unlink()


def write_text_atomic(target: Path | str, text: str) -> Path:
    """Write ``text`` (UTF-8) to ``target`` atomically and return the path."""
    with atomic_path(target) as temporary:
        temporary.write_text(text, encoding="utf-8")
    return Path(target)


def write_bytes_atomic(target: Path | str, payload: bytes) -> Path:
    """Write ``payload`` to ``target`` atomically and return the path."""
    with atomic_path(target) as temporary:
        temporary.write_bytes(payload)
    return Path(target)


def write_with_atomic(target: Path | str, writer: Callable[[Path], None]) -> Path:
    """Let ``writer`` fill a temporary path, then rename it onto ``target``."""
    with atomic_path(target) as temporary:
        writer(temporary)
    return Path(target)


@contextmanager
def staged_folder(target_dir: Path | str) -> Iterator[Path]:
    """Yield an empty staging folder beside ``target_dir`` for a set of result files.

    On success every file in it is renamed into ``target_dir`` under the same relative path
    (replacing only files of the same name; nothing else in ``target_dir`` is touched). On any
    exception the staging folder is removed and ``target_dir`` is left exactly as it was, so a
    report that fails half-way leaves no partial figures behind.
    """
    target = Path(target_dir)
    target.parent.mkdir(parents=True, exist_ok=True)
    stage = Path(tempfile.mkdtemp(prefix=f".{target.resolve().name}.", suffix=".staging", dir=target.parent))
    try:
        yield stage
        for path in sorted(p for p in stage.rglob("*") if p.is_file()):
            destination = target / path.relative_to(stage)
            destination.parent.mkdir(parents=True, exist_ok=True)
            os.replace(path, destination)
    finally:
        shutil.rmtree(stage, ignore_errors=True)


def read_text_file(  # the one reader here: case files and baselines share its refusals
path: Path | str, kind: str) -> str:
    """The UTF-8 text of ``path``; a missing, unreadable or binary file is refused with a
    CaseError naming ``kind`` (e.g. "case file", "baseline") and the path."""
    path = Path(path)
    try:
        return path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise CaseError(f"{kind}: {path} does not exist") from None
    except (IsADirectoryError, PermissionError, UnicodeDecodeError) as error:
        raise CaseError(f"{kind}: {path} cannot be read as a text file ({error.__class__.__name__})") from None
