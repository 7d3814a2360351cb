"""The one integer rule of the Python API.

Every public entry point that takes an integer passes it through as_int: a
bool, a float (even 2.0), a string or an integer outside [lo, hi] is refused
with TypeError/ValueError naming the parameter and its range, before C sees
a value it would cut to 32 or 64 bits.
"""
import ctypes
import numbers
import operator

import numpy as np

# the range of each C integer type a parameter goes to
U32 = (0, 2**32 - 1)
I32 = (-2**31, 2**31 - 1)
U64 = (0, 2**64 - 1)
SIZE = (0, 2**(8 * ctypes.sizeof(ctypes.c_size_t)) - 1)
UINT = (0, 2**(8 * ctypes.sizeof(ctypes.c_uint)) - 1)
INT = (-2**(8 * ctypes.sizeof(ctypes.c_int) - 1), 2**(8 * ctypes.sizeof(ctypes.c_int) - 1) - 1)


def as_int(value, name: str, lo: int = 0, hi: int = 2**64 - 1) -> int:
    """value as a Python int in [lo, hi]: TypeError for a bool or a
    non-integer (1.5, "3", 2.0), ValueError outside the range."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (numbers.Integral, np.integer)):
        raise TypeError(f"{name} must be an integer in {lo} .. {hi}, "
                        f"not {type(value).__name__} {value!r}")
    v = operator.index(value)
    if not lo <= v <= hi:
        raise ValueError(f"{name} = {v} is outside {lo} .. {hi}")
    return v


def as_real(value, name: str) -> float:
    """value as a float: TypeError for a bool or a non-number."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (numbers.Real, np.floating,
                                                                      np.integer)):
        raise TypeError(f"{name} must be a real number, not {type(value).__name__} {value!r}")
    return float(value)
