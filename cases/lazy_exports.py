"""A package's public names imported on first use (PEP 562), so importing the package stays cheap.

``lumped`` and ``multibody`` re-export their ``simulate`` (and more) from modules that load numba
or Exudyn. Importing the package (e.g. for its registry entry, ``lumped.entry``) must not load
those engines, so the names are looked up on first use instead. A re-exported function with the
name of its own submodule (``lumped.simulate`` in ``lumped/simulate.py``) stays the function:
importing the submodule would otherwise set the package attribute to the module.
"""

from __future__ import annotations

import importlib
import sys
import types
from collections.abc import Mapping
from typing import Any


def lazy_exports(package: str, exports: Mapping[str, str]) -> None:
    """Make each ``name`` of ``exports`` (name -> module defining it) an attribute of ``package`` on first use.

    The modules must lie inside ``package`` (the layer rules of ``tests/test_architecture.py`` read
    import statements only, so a name loaded from elsewhere would slip past them).
    """
    outside = sorted(module for module in exports.values() if not module.startswith(f"{package}."))
    if outside:
        raise ValueError(f"lazy exports of {package!r} must come from its own modules, not {outside}")

    class LazyPackage(types.ModuleType):
        def __getattr__(self, name: str) -> Any:
            if name not in exports:
                raise AttributeError(f"module {package!r} has no attribute {name!r}")
            value = getattr(importlib.import_module(exports[name]), name)
            types.ModuleType.__setattr__(self, name, value)
            return value

        def __setattr__(self, name: str, value: Any) -> None:
            if name in exports and isinstance(value, types.ModuleType) and value.__name__ == f"{package}.{name}":
                return  # the import system binding the submodule of the same name: the exported name wins
            types.ModuleType.__setattr__(self, name, value)

        def __dir__(self) -> list[str]:
            return sorted(set(super().__dir__()) | set(exports))

    sys.modules[package].__class__ = LazyPackage
