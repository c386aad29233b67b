"""Argument checks shared by the package's functions: arrays of the right dtype and shape,
tables with named columns, labels of the expected values. Each failure raises TypeError
(a wrong dtype) or ValueError (a wrong shape or value) with one line naming the argument."""

import numpy as np


def float_array(a, name, ndim=None):
    """`a` as a C-contiguous float64 array; integers and floats are accepted, anything else
    (strings, objects, complex, bool) is a TypeError."""
    arr = np.asarray(a)
    if arr.dtype.kind not in "fiu":
        raise TypeError(f"{name}: dtype {arr.dtype}; expected a real-valued numeric array")
    if ndim is not None and arr.ndim not in ((ndim,) if isinstance(ndim, int) else ndim):
        raise ValueError(f"{name}: shape {arr.shape}; expected {_dims(ndim)} dimensions")
    return np.ascontiguousarray(arr, dtype=np.float64)


def _dims(ndim):
    return str(ndim) if isinstance(ndim, int) else " or ".join(map(str, ndim))


def table(X, name="X", columns=None):
    """(float64 matrix, column names) of a DataFrame or a 2-D array. With `columns`, a DataFrame's
    columns are taken by name in that order and an array must have exactly that many columns."""
    if hasattr(X, "columns") and hasattr(X, "to_numpy"):
        names = [str(c) for c in X.columns]
        if columns is not None:
            missing = [c for c in columns if c not in names]
            if missing:
                raise ValueError(
                    f"{name}: no column {missing[0]!r}; expected the columns {', '.join(columns)}"
                )
            X = X[list(columns)]
            names = list(columns)
        m = float_array(X.to_numpy(), name, ndim=2)
    else:
        m = float_array(X, name, ndim=2)
        names = list(columns) if columns is not None else [f"x{i}" for i in range(m.shape[1])]
        if m.shape[1] != len(names):
            raise ValueError(
                f"{name}: {m.shape[1]} columns; expected {len(names)} ({', '.join(names)})"
            )
    if m.shape[0] == 0:
        raise ValueError(f"{name}: no rows; expected at least one")
    if not np.isfinite(m).all():
        i, j = np.argwhere(~np.isfinite(m))[0]
        raise ValueError(f"{name}: row {i}, column {names[j]!r} is {m[i, j]}; expected a finite number")
    return m, names


def pm1(y, name="y", n=None):
    """Labels as int8 +1 / -1 (+1 = the good outcome)."""
    arr = np.asarray(y)
    if arr.ndim != 1:
        raise ValueError(f"{name}: shape {arr.shape}; expected one label per row")
    if arr.dtype.kind not in "iuf":
        raise TypeError(f"{name}: dtype {arr.dtype}; expected +1 / -1 labels")
    bad = ~np.isin(arr, (1, -1))
    if bad.any():
        i = int(np.argmax(bad))
        raise ValueError(f"{name}: label {i} is {arr[i]}; expected +1 (the good outcome) or -1")
    if n is not None and arr.shape[0] != n:
        raise ValueError(f"{name}: {arr.shape[0]} labels for {n} rows")
    return arr.astype(np.int8)


def flags(y, name="y", n=None):
    """A binary target (bool, or 0 / 1) as bool: True = the class the rules describe."""
    arr = np.asarray(y)
    if arr.ndim != 1:
        raise ValueError(f"{name}: shape {arr.shape}; expected one value per row")
    if arr.dtype.kind == "b":
        out = arr
    elif arr.dtype.kind in "iuf" and np.isin(arr, (0, 1)).all():
        out = arr.astype(bool)
    else:
        raise ValueError(f"{name}: expected a binary target (bool or 0 / 1), got values {np.unique(arr)[:5]}")
    if n is not None and out.shape[0] != n:
        raise ValueError(f"{name}: {out.shape[0]} values for {n} rows")
    return np.ascontiguousarray(out)


class Params:
    """scikit-learn's parameter protocol over the names in `_PARAMS` (the constructor's)."""

    _PARAMS = ()

    def get_params(self, deep=True):
        return {k: getattr(self, k) for k in self._PARAMS}

    def set_params(self, **params):
        for k, v in params.items():
            if k not in self._PARAMS:
                raise ValueError(
                    f"{type(self).__name__} has no parameter {k!r}; expected one of {', '.join(self._PARAMS)}"
                )
            setattr(self, k, v)
        return self
