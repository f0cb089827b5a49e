"""Finding domains: the names ``--domain`` can select ($BT_ACTION_DOMAIN_PATH, ``bt_action.domains`` entry
points, the shipped ones) and the ``domain.yaml`` a name, folder or file means."""

from __future__ import annotations

from pathlib import Path
from typing import NamedTuple

from ..config.resources import domains_dir
from ..errors import ConfigError, ConfigErrors
from .calls import NAME
from .model import close_hint

DOMAIN_FILE = "domain.yaml"

DOMAIN_PATH_VAR = "BT_ACTION_DOMAIN_PATH"
DOMAIN_ENTRY_POINTS = "bt_action.domains"


class FoundDomain(NamedTuple):
    """A domain that a name selects: its ``domain.yaml`` and where it was found."""

    path: Path
    source: str  # "path" ($BT_ACTION_DOMAIN_PATH), "package" (an entry point) or "shipped"


def find_domains() -> dict[str, FoundDomain]:
    """Every domain a name can select, sorted by name. The first place that has a name wins it:

    1. ``path``: the folders listed in ``$BT_ACTION_DOMAIN_PATH`` (separated like ``PATH``: ':' on POSIX),
       in order; each sub-folder holding ``domain.yaml`` is a domain named after the sub-folder;
    2. ``package``: the entry points of group ``bt_action.domains`` of installed distributions, named after
       the entry point. Its value is a module or package whose folder holds ``domain.yaml``
       (``warehouse = "my_robots.warehouse"``), or a callable returning the path of a domain folder or of a
       ``domain.yaml`` (``warehouse = "my_robots:warehouse_path"``). One that fails to load, or names no
       ``domain.yaml``, is skipped with a warning;
    3. ``shipped``: bt-action's own ``domains/``.

    So a folder on the path can stand in for a shipped domain of the same name.
    """
    import os

    found: dict[str, FoundDomain] = {}
    roots = [Path(f) for f in os.environ.get(DOMAIN_PATH_VAR, "").split(os.pathsep) if f]
    for source, domains in [*(("path", _domain_folders(root)) for root in roots),
                            ("package", _entry_point_domains()), ("shipped", _domain_folders(domains_dir()))]:
        for name, path in domains:
            found.setdefault(name, FoundDomain(path, source))
    return dict(sorted(found.items()))


def _domain_folders(root: Path) -> list[tuple[str, Path]]:
    if not root.is_dir():
        return []
    return [(d.name, d / DOMAIN_FILE) for d in sorted(root.iterdir()) if (d / DOMAIN_FILE).is_file()]


def _entry_point_domains() -> list[tuple[str, Path]]:
    import warnings
    from importlib.metadata import entry_points
    from types import ModuleType

    found = []
    for point in entry_points(group=DOMAIN_ENTRY_POINTS):
        where = f"entry point {point.name} = {point.value!r} ({DOMAIN_ENTRY_POINTS})"
        try:
            target = point.load()
            if isinstance(target, ModuleType):
                path = Path(target.__file__).parent if target.__file__ else Path(next(iter(target.__path__)))
            else:
                path = Path(target())
        except Exception as exc:  # a broken plug-in must not hide the other domains
            warnings.warn(f"{where}: skipped, it failed to load: {exc}", stacklevel=2)
            continue
        if domain_file(path).is_file():
            found.append((point.name, domain_file(path)))
        else:
            warnings.warn(f"{where}: skipped, {path} holds no {DOMAIN_FILE}", stacklevel=2)
    return found


def available_domains() -> dict[str, Path]:
    """Every domain a name can select (see ``find_domains``): name -> path of its ``domain.yaml``."""
    return {name: found.path for name, found in find_domains().items()}


def resolve_domain(name_or_path: str | Path) -> Path:
    """The ``domain.yaml`` meant by a domain's name (see ``find_domains``), a folder holding one, or a file."""
    text = str(name_or_path)
    if isinstance(name_or_path, str) and NAME.fullmatch(text) and (known := available_domains().get(text)):
        return known
    path = Path(name_or_path)
    if path.is_file():
        return path
    if path.is_dir():
        if (path / DOMAIN_FILE).is_file():
            return path / DOMAIN_FILE
        raise ConfigErrors([ConfigError(text, 0, 0, "", f"folder has no {DOMAIN_FILE}",
                                        "a domain folder holds domain.yaml")])
    names = available_domains()
    listing = ", ".join(names) or "none"
    close = close_hint(text, names)
    hint = (close + " " if close else "") + f"known domains: {listing}; or give a path to a domain folder"
    raise ConfigErrors([ConfigError(text, 0, 0, "", f"unknown domain {text!r} (no such known domain, "
                                                    "folder or file)", hint)])


def domain_file(path: str | Path) -> Path:
    """The domain file of ``path``: its ``domain.yaml`` when it is a folder."""
    path = Path(path)
    return path / DOMAIN_FILE if path.is_dir() else path


