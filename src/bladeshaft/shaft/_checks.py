"""Validators of the shaft package: each error names the field and what is expected."""

from __future__ import annotations

import numpy as np

from .._validate import as_array
from ..errors import ModelError


def as_flag(value, *, name: str) -> bool:
    """A genuine boolean (``True``/``False``, numpy booleans included)."""
    if not isinstance(value, bool | np.bool_):
        raise ModelError(f"{name} must be True or False; got {value!r}")
    return bool(value)


def as_index(value, *, name: str, size: int) -> int:
    """An integer index ``0 <= value < size`` (booleans refused)."""
    if isinstance(value, bool | np.bool_) or not isinstance(value, int | np.integer):
        raise ModelError(f"{name} must be an integer station index; got {value!r}")
    if not 0 <= int(value) < size:
        raise ModelError(f"{name} must be a station index 0..{size - 1}; got {int(value)}")
    return int(value)


def as_station(value, *, name: str) -> int:
    """A nonnegative integer station index (its upper bound is checked on assembly)."""
    if isinstance(value, bool | np.bool_) or not isinstance(value, int | np.integer):
        raise ModelError(f"{name} must be an integer station index; got {value!r}")
    if int(value) < 0:
        raise ModelError(f"{name} must be a station index >= 0; got {int(value)}")
    return int(value)


def as_increasing(value, *, name: str, min_size: int = 2) -> np.ndarray:
    """A read-only 1-D float array of at least ``min_size`` strictly increasing entries."""
    arr = as_array(value, name=name, shape=(None,))
    if arr.size < min_size:
        raise ModelError(f"{name} must hold at least {min_size} values; got {arr.size}")
    step = np.diff(arr)
    if np.any(step <= 0):
        i = int(np.flatnonzero(step <= 0)[0])
        raise ModelError(f"{name} must be strictly increasing; entry {i + 1} "
                         f"({arr[i + 1]:g}) does not exceed entry {i} ({arr[i]:g})")
    return arr


def as_per_element(value, *, name: str, n_elements: int, positive: bool = False,
                   nonnegative: bool = False) -> np.ndarray:
    """One value per element: a scalar is broadcast, an array must have ``n_elements``."""
    arr = as_array(value, name=name, positive=positive, nonnegative=nonnegative)
    if arr.ndim == 0:
        arr = np.full(n_elements, float(arr))
        arr.setflags(write=False)
        return arr
    return as_array(arr, name=name, shape=(n_elements,))


def as_square(value, *, name: str, size: int, symmetric: bool = False,
              skew: bool = False) -> np.ndarray:
    """A read-only finite ``size`` x ``size`` array, optionally (skew-)symmetric."""
    arr = as_array(value, name=name, shape=(size, size), symmetric=symmetric)
    if skew:
        scale = max(float(np.max(np.abs(arr), initial=0.0)), np.finfo(float).tiny)
        if np.max(np.abs(arr + arr.T), initial=0.0) > 1e-9 * scale:
            raise ModelError(f"{name} must be skew-symmetric (G = -G^T)")
    return arr
