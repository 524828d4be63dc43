"""Validators of the shaft package: each error names the field and what is expected."""

from __future__ import annotations

import numpy as np

from .._validate import as_array
from ..errors import ModelError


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
