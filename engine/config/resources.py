"""Where the shipped schemas, trees and domains live, in a checkout and in an installed wheel."""

from __future__ import annotations

from functools import cache
from pathlib import Path

_PACKAGE = Path(__file__).resolve().parent.parent  # engine/ (this file is engine/config/resources.py)
DEFAULT_DOMAIN = "kitchen"  # the shipped domain used when none is named: the one domain name the engine knows


@cache
def data_root() -> Path:
    """The folder holding ``schemas/``, ``trees/`` and ``domains/``.

    In a source checkout (or an editable install) that is the repository root; a wheel carries copies
    under ``engine/_data``.
    """
    for candidate in (_PACKAGE / "_data", _PACKAGE.parent):
        if (candidate / "schemas").is_dir() and (candidate / "trees").is_dir():
            return candidate
    raise FileNotFoundError("bt-action's data files (schemas/, trees/, domains/) are missing; reinstall")


def schemas_dir() -> Path:
    """The shipped JSON Schemas folder."""
    return data_root() / "schemas"


def trees_dir() -> Path:
    """The shipped trees folder."""
    return data_root() / "trees"


def domains_dir() -> Path:
    """The shipped domains folder."""
    return data_root() / "domains"
