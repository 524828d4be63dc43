"""Reading and writing ``.npz`` array files safely: headers first, never a pickle.

:func:`read_npz` opens the archive, reads every member's ``.npy`` header (shape, dtype)
before inflating anything, refuses object arrays (pickled Python data, which bladeshaft
never loads) and totals past :data:`~bladeshaft.limits.MAX_ARRAY_FILE_BYTES`, and turns
every way a file can be broken (empty, truncated, not a zip, damaged) into one
:class:`~bladeshaft.errors.ModelError` naming the file. :func:`write_npz_atomic` writes a
file under a temporary name beside the target and renames it into place, so a reader never
sees half a file.
"""

from __future__ import annotations

import os
import tempfile
import zipfile
import zlib
from pathlib import Path

import numpy as np

from .errors import ModelError
from .limits import MAX_ARRAY_FILE_BYTES

__all__ = ["read_npz", "npz_headers", "write_npz_atomic"]


def _member_header(archive: zipfile.ZipFile, info: zipfile.ZipInfo):
    with archive.open(info) as f:
        version = np.lib.format.read_magic(f)
        if version == (1, 0):
            shape, _, dtype = np.lib.format.read_array_header_1_0(f)
        elif version in ((2, 0), (3, 0)):
            shape, _, dtype = np.lib.format.read_array_header_2_0(f)
        else:
            raise ValueError(f"unknown .npy format version {version}")
    return shape, dtype


def npz_headers(path: str | Path, *, max_bytes: int = MAX_ARRAY_FILE_BYTES) -> dict:
    """``{key: (shape, dtype)}`` of every array of an ``.npz`` file, nothing inflated.

    Raises
    ------
    ModelError
        If the file is missing, empty, not an ``.npz`` archive, damaged, holds a pickled
        object array, or would inflate past ``max_bytes``.
    """
    path = Path(path)
    source = str(path)
    if not path.exists():
        raise ModelError(f"file not found: {source}")
    if not path.is_file():
        raise ModelError(f"{source} is not a file")
    if path.stat().st_size == 0:
        raise ModelError(f"{source} is empty (0 bytes): not an .npz file")
    headers, total = {}, 0
    try:
        with zipfile.ZipFile(path) as archive:
            for info in archive.infolist():
                if not info.filename.endswith(".npy"):
                    raise ModelError(f"{source}: member {info.filename!r} is not a .npy array")
                shape, dtype = _member_header(archive, info)
                key = info.filename[:-4]
                if dtype.hasobject:
                    raise ModelError(f"{source}: array {key!r} holds Python objects (pickled "
                                     "data); bladeshaft reads plain numeric arrays only")
                total += int(np.prod(shape, dtype=np.int64)) * dtype.itemsize
                if total > max_bytes:
                    raise ModelError(f"{source}: the arrays would take more than "
                                     f"{max_bytes / 1024**3:.1f} GiB of memory once read "
                                     f"(array {key!r} has shape {shape}); refused "
                                     "(bladeshaft.limits.MAX_ARRAY_FILE_BYTES)")
                headers[key] = (shape, dtype)
    except ModelError:
        raise
    except (zipfile.BadZipFile, zipfile.LargeZipFile):
        raise ModelError(f"{source} is not an .npz archive (a zip of .npy arrays)") from None
    except (OSError, EOFError, ValueError, zlib.error, NotImplementedError) as exc:
        raise ModelError(f"{source} is damaged or truncated ({type(exc).__name__})") from None
    return headers


def read_npz(path: str | Path, *, max_bytes: int = MAX_ARRAY_FILE_BYTES) -> dict:
    """Every array of an ``.npz`` file, checked by :func:`npz_headers` before reading."""
    headers = npz_headers(path, max_bytes=max_bytes)
    source = str(path)
    try:
        with np.load(path, allow_pickle=False) as data:
            arrays = {key: data[key] for key in headers}
    except (OSError, EOFError, ValueError, zipfile.BadZipFile, zlib.error) as exc:
        raise ModelError(f"{source} is damaged or truncated ({type(exc).__name__})") from None
    for key, (shape, dtype) in headers.items():
        if arrays[key].shape != tuple(shape) or arrays[key].dtype != dtype:
            raise ModelError(f"{source}: array {key!r} does not match its own header")
    return arrays


def write_npz_atomic(path: str | Path, arrays: dict, *, compressed: bool = False) -> Path:
    """Write ``arrays`` to ``path`` through a temporary file in the same folder.

    The rename replaces whatever ``path`` was (a symlink included: the link itself, never
    its target), so a concurrent reader sees the old file or the new one, never a mix.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as f:
            (np.savez_compressed if compressed else np.savez)(f, **arrays)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path
