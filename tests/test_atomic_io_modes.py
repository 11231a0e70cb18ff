"""Result files get the permissions of any file the user creates (0666 & ~umask), still written
atomically (issue 9 item 7): a temporary file from tempfile would be 0600."""

from __future__ import annotations

import os
import stat

import numpy as np
import pytest

from cases.atomic_io import staged_folder, write_bytes_atomic, write_text_atomic, write_with_atomic


@pytest.fixture
def umask():
    """Set the process umask for one test and restore it afterwards."""
    previous = os.umask(0o022)
    os.umask(previous)
    yield lambda mask: os.umask(mask)
    os.umask(previous)


def _mode(path) -> int:
    return stat.S_IMODE(os.stat(path).st_mode)


@pytest.mark.parametrize("mask, expected", [(0o022, 0o644), (0o077, 0o600), (0o002, 0o664)])
def test_every_writer_gives_the_umask_mode(tmp_path, umask, mask, expected):
    umask(mask)
    text = write_text_atomic(tmp_path / "lines.json", "{}\n")
    payload = write_bytes_atomic(tmp_path / "bearing.glb", b"\x00\x01")
    array = write_with_atomic(tmp_path / "response.npz", lambda path: np.savez(path, t_s=np.arange(3.0)))
    with staged_folder(tmp_path / "report") as stage:
        write_text_atomic(stage / "figures" / "a.txt", "a")
    staged = tmp_path / "report" / "figures" / "a.txt"
    for path in (text, payload, array, staged):
        assert _mode(path) == expected, (path.name, oct(_mode(path)))
    plain = tmp_path / "plain.txt"
    plain.write_text("x")
    assert _mode(plain) == expected  # the same as a file opened the ordinary way


def test_a_replaced_file_takes_the_new_mode_and_nothing_is_left_behind(tmp_path, umask):
    umask(0o022)
    target = tmp_path / "report.md"
    target.write_text("old")
    os.chmod(target, 0o600)
    write_text_atomic(target, "new")
    assert target.read_text() == "new" and _mode(target) == 0o644
    assert sorted(p.name for p in tmp_path.iterdir()) == ["report.md"]
