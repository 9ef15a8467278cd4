"""Read-only containers for values that are cached and shared between callers.

A catalogue entry, a DATCOM chart file or the MIL-F-8785C table is loaded once and the
same object is handed to every caller, so one caller must not be able to change what the
next one gets. :func:`deep_freeze` turns a parsed JSON/TOML value into one that cannot be
changed: mappings become :class:`FrozenDict` (a ``dict`` that refuses every mutation, so
``json.dumps`` and ``dict(...)`` still work), lists become tuples, numpy arrays read-only
copies. Floor module: it imports nothing from flightdyn.
"""

from __future__ import annotations

from typing import Any, NoReturn

import numpy as np

__all__ = ["FrozenDict", "deep_freeze", "freeze_fields"]


class FrozenDict(dict):
    """A ``dict`` that cannot be changed; ``dict(d)`` or ``copy.deepcopy(d)`` give a
    changeable copy."""

    def _read_only(self, *args: Any, **kwargs: Any) -> NoReturn:
        raise TypeError("this mapping is read-only (a cached value shared by every caller); "
                        "copy it with dict(...) or copy.deepcopy(...) to change it")

    __setitem__ = __delitem__ = __ior__ = _read_only
    clear = pop = popitem = setdefault = update = _read_only

    def __copy__(self) -> dict:
        return dict(self)

    def __deepcopy__(self, memo: dict) -> dict:
        import copy
        return {copy.deepcopy(k, memo): copy.deepcopy(v, memo) for k, v in self.items()}

    def __reduce__(self):
        return (FrozenDict, (dict(self),))

    def __repr__(self) -> str:
        return f"FrozenDict({dict.__repr__(self)})"


def deep_freeze(value: Any) -> Any:
    """``value`` with every mapping, list and array inside it made read-only."""
    if isinstance(value, dict):
        return FrozenDict({k: deep_freeze(v) for k, v in value.items()})
    if isinstance(value, (list, tuple)):
        return tuple(deep_freeze(v) for v in value)
    if isinstance(value, np.ndarray):
        out = np.array(value)
        out.setflags(write=False)
        return out
    return value


def freeze_fields(obj: Any, *names: str) -> None:
    """Make the named fields of a frozen dataclass read-only all the way down (each replaced
    by its :func:`deep_freeze`); called from the class's ``__post_init__``."""
    for name in names:
        object.__setattr__(obj, name, deep_freeze(getattr(obj, name)))
