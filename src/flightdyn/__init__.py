"""flightdyn: aircraft and rotorcraft flight dynamics and control.

The package has two layers (see docs/architecture.md):

* a numerical core working on plain floats and numpy arrays in SI units and
  radians (``flightdyn.linear``, ``flightdyn.atmosphere``, ``flightdyn.derivatives``);
* a public layer that parses units at the edges, validates input and returns
  named, frozen result objects (``flightdyn.catalog``, ``flightdyn.io``,
  ``flightdyn.cli``).

For notebooks, the everyday entry points are attributes of the package
(:mod:`flightdyn.api`, docs/python-api.md)::

    import flightdyn as fd
    ac = fd.load("b747-fc5")               # what the command line's TARGET names
    fd.modes(ac)                           # modes of both axes, a table in a notebook
    fd.response(ac, "eta", amplitude=fd.deg(1), t_end=20).to_dataframe()
    fd.simulate(ac, 30, inputs="eta:doublet:2deg:1s@1s")
    fd.rotor.hover("uh-60a", thrust=80e3)

They are imported on first use (PEP 562 module ``__getattr__``), so ``import flightdyn``
itself stays light.
"""

from __future__ import annotations

import importlib

__version__ = "0.1.0"

#: name -> (module, attribute) of the lazily imported entry points; attribute None: the
#: module itself
_LAZY = {
    "load": ("flightdyn.api", "load"), "models": ("flightdyn.api", "models"),
    "modes": ("flightdyn.api", "modes"), "response": ("flightdyn.api", "response"),
    "trim": ("flightdyn.api", "trim"), "linearize": ("flightdyn.api", "linearize"),
    "simulate": ("flightdyn.api", "simulate"),
    "simulate_batch": ("flightdyn.api", "simulate_batch"),
    # the subpackage, callable (flightdyn.handling.__init__): importing it sets the package
    # attribute anyway, so that a function of the same name could not stay
    "handling": ("flightdyn.handling", None),
    "nonlinear_model": ("flightdyn.api", "nonlinear_model"),
    "rotor": ("flightdyn.api.rotor", None),
    # the subpackage, callable like handling: fd.sweep(...) is flightdyn.sweep.sweep(...)
    "sweep": ("flightdyn.sweep", None),
    "deg": ("flightdyn.units", "deg"), "ft": ("flightdyn.units", "ft"),
    "catalogue": ("flightdyn.catalog", "names"),
}

__all__ = ["__version__", *_LAZY]


def __getattr__(name: str) -> object:
    try:
        module, attr = _LAZY[name]
    except KeyError:
        raise AttributeError(f"module 'flightdyn' has no attribute '{name}'") from None
    mod = importlib.import_module(module)
    value = mod if attr is None else getattr(mod, attr)
    globals()[name] = value  # later look-ups skip this function
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_LAZY))
