"""The optional features and the extra that installs each (SPEC §10, §14: a missing optional
dependency is one line naming the extra to install, exit code 2 — never a traceback).

Every import of an optional package goes through `require`; ``pip install 'eaoa[all]'``
installs every extra.

    rasterio = require("rasterio", "terrain", "a DSM GeoTIFF")
    # -> MissingExtraError: a DSM GeoTIFF needs rasterio, which is not installed:
    #    pip install 'eaoa[terrain]'
"""

from __future__ import annotations

import importlib
from types import ModuleType

from eaoa.errors import UserInputError

__all__ = ["EXTRAS", "MissingExtraError", "missing_extra_message", "require", "require_extra"]

#: extra -> the modules it brings (pyproject.toml's [project.optional-dependencies]; a test
#: holds the two together).
EXTRAS: dict[str, tuple[str, ...]] = {
    "batch": ("dask", "distributed", "pyarrow"),
    # (pyarrow: WPL missions read in one pass, `eaoa.flight.mission`; numpy's parser without it)
    "flight": ("pymavlink", "pyulog", "gpxpy", "pyarrow"),
    "terrain": ("rasterio", "laspy", "lazrs", "osmium"),
    "mesh": ("trimesh",),
    "route": ("ortools",),  # phase 1's optimised order of many pieces (eaoa.topview.order)
    "sim": ("embreex",),  # meshes in `eaoa sim` cast by Embree (else a numpy kernel)
}


class MissingExtraError(UserInputError):
    """An optional feature was used without its extra installed (exit code 2, one line)."""


def missing_extra_message(what: str, module: str, extra: str) -> str:
    """``<what> needs <module>, which is not installed: pip install 'eaoa[<extra>]'``."""
    return f"{what} needs {module}, which is not installed: pip install 'eaoa[{extra}]'"


def require(module: str, extra: str, what: str, *,
            error: type[UserInputError] = MissingExtraError) -> ModuleType:
    """Import ``module`` (dotted names allowed) of the extra ``extra``, or raise ``error`` with
    one line naming the package that is missing (``module`` or one it needs) and the extra.

    ``what`` is the feature, as the user asked for it ("batch runs", "reading ULog files",
    "terrain: a 'dsm' source"); ``error`` lets a caller keep its own class (a `ScenarioError`
    that the scenario loader places under its key).
    """
    try:
        return importlib.import_module(module)
    except ModuleNotFoundError as err:  # the package, or one it needs, is not installed
        missing = (err.name or module).split(".")[0]
        raise error(missing_extra_message(what, missing, extra)) from None
    except ImportError as err:  # installed but broken (a missing shared library...)
        raise error(f"{what} needs {module.split('.')[0]}, which fails to import ({err}): "
                    f"pip install --force-reinstall 'eaoa[{extra}]'") from None


def require_extra(extra: str, what: str, *, modules: tuple[str, ...] | None = None,
                  error: type[UserInputError] = MissingExtraError) -> None:
    """Check, before anything is written, that every module of ``extra`` (or only ``modules``
    of it) imports; `require`'s one line for the first that does not."""
    for module in modules if modules is not None else EXTRAS[extra]:
        require(module, extra, what, error=error)
