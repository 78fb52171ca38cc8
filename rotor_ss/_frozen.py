"""Read-only inputs and results: a frozen dataclass whose arrays cannot be written either (private).

A frozen dataclass refuses new attribute values, but its numpy arrays and dicts stay writeable, so a
cached object (``Case.fit()``), a rotor or a result handed to two callers could be changed by one behind
the other's back. :func:`freeze` makes every array field read-only and every dict a read-only mapping;
the classes call it at the end of ``__post_init__`` (or inherit it from :class:`ReadOnly`).
"""

from __future__ import annotations

import dataclasses

import numpy as np

__all__ = ["FrozenDict", "read_only", "freeze", "ReadOnly"]


class FrozenDict(dict):
    """A dict that refuses changes (and still pickles, unlike ``types.MappingProxyType``)."""

    def _refuse(self, *args, **kwargs):
        raise TypeError("this mapping is read-only (it belongs to a frozen rotor_ss object)")

    __setitem__ = __delitem__ = __ior__ = clear = pop = popitem = setdefault = update = _refuse

    def __reduce__(self):
        return (FrozenDict, (dict(self),))


def read_only(value):
    """ndarray: read-only (the array itself); dict: a FrozenDict of read-only values; list: a tuple."""
    if isinstance(value, np.ndarray):
        value.setflags(write=False)
        return value
    if isinstance(value, dict):
        return FrozenDict({key: read_only(v) for key, v in value.items()})
    if isinstance(value, (list, tuple)):
        return tuple(read_only(v) for v in value)
    return value


def freeze(obj):
    """Make every ndarray field of the dataclass ``obj`` read-only and every dict field a FrozenDict."""
    for f in dataclasses.fields(obj):
        object.__setattr__(obj, f.name, read_only(getattr(obj, f.name)))


class ReadOnly:
    """Mixin of the frozen result dataclasses: their arrays and dicts are read-only after construction."""

    def __post_init__(self):
        freeze(self)
