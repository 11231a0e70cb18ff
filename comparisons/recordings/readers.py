"""The registry of recording readers, and the choice of one by an explicit kind or by content.

A reader is a :class:`RecordingReader` (kind, description, ``read(path, options) -> RawChannel``).
``auto`` goes by the file's content: a ``.npy`` magic number means npy; a Matlab file (its
header, or a ``.mat`` name, since Matlab 4 files have no header) means cwru if it holds CWRU
channel variables and mat (the generic reader, which needs ``--measured-variable`` and
``--measured-rate-hz``) if not; UTF-8 text (or a ``.csv`` name, so that the CSV reader says what
is wrong with it) means csv. A new reader is one more entry in :data:`READERS` (and its kind in
``recording.KINDS``, the option's choices).
"""

from __future__ import annotations

import codecs
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from cases.errors import CaseError
from comparisons.recordings.matlab import is_cwru, read_cwru, read_matlab
from comparisons.recordings.recording import (
    MeasuredRecording,
    RawChannel,
    RecordingOptions,
    finish_recording,
    option_name,
)
from comparisons.recordings.tables import read_csv, read_npy

_NPY_MAGIC = b"\x93NUMPY"
_MATLAB_V5_MAGIC = b"MATLAB"
_SNIFF_BYTES = 4096


@dataclass(frozen=True)
class RecordingReader:
    """One kind of recording file and how to read a channel of it."""

    kind: str
    description: str
    read: Callable[[Path, RecordingOptions], RawChannel]


READERS: dict[str, RecordingReader] = {
    reader.kind: reader
    for reader in (
        RecordingReader("cwru", "CWRU Matlab file: channels DE/FE/BA in g, speed X<nnn>RPM, rate from the name", read_cwru),
        RecordingReader("mat", "any Matlab file: the vector --measured-variable at --measured-rate-hz", read_matlab),
        RecordingReader("csv", "CSV text: a column (--channel), rate from a time_s column or --measured-rate-hz", read_csv),
        RecordingReader("npy", "numpy .npy: a 1-D array or a column (--channel) of a 2-D one", read_npy),
    )
}


def detect_kind(path: Path) -> str:
    """The reader kind for ``path`` from its content (see the module docstring)."""
    with open(path, "rb") as handle:
        head = handle.read(_SNIFF_BYTES)
    if head.startswith(_NPY_MAGIC):
        return "npy"
    if head.startswith(_MATLAB_V5_MAGIC) or path.suffix.lower() == ".mat":
        return "cwru" if is_cwru(path) else "mat"
    text = codecs.getincrementaldecoder("utf-8")(errors="replace").decode(head, final=False)
    if path.suffix.lower() == ".csv" or ("\ufffd" not in text and "\x00" not in text):
        return "csv"
    raise CaseError(
        f"{option_name('kind')}: cannot tell what kind of recording {path.name} is (suffix {path.suffix!r}; "
        f"not a Matlab, .npy or text file); allowed: {', '.join(READERS)}"
    )


def read_recording(path: Path | str, options: RecordingOptions | None = None) -> MeasuredRecording:
    """Read one channel of the recording at ``path`` with the reader ``options.kind`` (or the one
    its content calls for), in m/s², along ``options.direction``."""
    path, options = Path(path), options or RecordingOptions()
    if not path.is_file():
        raise CaseError(f"--measured: recording {str(path)!r} does not exist or is not a file")
    kind = detect_kind(path) if options.kind == "auto" else options.kind
    return finish_recording(path, kind, READERS[kind].read(path, options), options)
