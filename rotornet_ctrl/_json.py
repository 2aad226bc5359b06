"""Conversion of results to JSON types, shared by the CLI and the report."""

import math

import numpy as np

__all__ = ["jsonable"]


def jsonable(obj):
    """Convert numpy scalars/arrays and dataclass-like objects to JSON types.

    Non-finite floats are an error: a result that contains NaN has not been
    computed, and the caller must say why instead.
    """
    if isinstance(obj, dict):
        return {str(k): jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [jsonable(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return jsonable(obj.tolist())
    if isinstance(obj, (np.floating, float)):
        x = float(obj)
        if not math.isfinite(x):
            raise ValueError(f"refusing to write a non-finite number ({x}) to JSON")
        return x
    if isinstance(obj, (np.integer,)):
        return int(obj)
    if isinstance(obj, (np.bool_,)):
        return bool(obj)
    return obj
