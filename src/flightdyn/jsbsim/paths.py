"""Where a JSBSim aircraft is: ``jsbsim:NAME`` (bundled with the installed jsbsim package),
a JSBSim aircraft folder (``.../aircraft/NAME/`` holding ``NAME.xml``) or the aircraft's
XML file itself. One place for the lookup, used by the trim/linearisation and by the XML
aerodynamics reader.

JSBSim's layout (JSBSim Reference Manual, "Configuration files"): a *root* directory with
``aircraft/NAME/NAME.xml``, ``engine/`` and ``systems/``; an aircraft's ``<propulsion>``
names engine files found under the root's ``engine/`` directory or the aircraft's own
``Engines/`` folder.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from ..errors import InputError

__all__ = ["JSBSimAircraft", "PREFIX", "is_jsbsim_target", "locate", "bundled_root",
           "bundled_names", "require_jsbsim"]

#: The TARGET prefix that names an aircraft bundled with the installed jsbsim package.
PREFIX = "jsbsim:"

_INSTALL = "install it with: pip install 'flightdyn[jsbsim]'"


@dataclass(frozen=True)
class JSBSimAircraft:
    """A located JSBSim aircraft: its name (the XML file's stem), its XML file and the
    JSBSim root directory that holds its ``engine/`` and ``systems/`` folders."""

    name: str
    xml: Path
    root: Path
    bundled: bool

    @property
    def label(self) -> str:
        """How the user named it: ``jsbsim:NAME`` or the path."""
        return f"{PREFIX}{self.name}" if self.bundled else str(self.xml)


def require_jsbsim():
    """Import and return the ``jsbsim`` module, or raise an error that says how to get it."""
    try:
        import jsbsim  # noqa: PLC0415 - optional dependency, imported on use
    except ImportError as exc:  # pragma: no cover - exercised only without jsbsim
        raise InputError(f"JSBSim aircraft need the jsbsim package, which is not installed; "
                         f"{_INSTALL}") from exc
    return jsbsim


def bundled_root() -> Path:
    """The root directory of the aircraft bundled with the installed jsbsim package."""
    return Path(require_jsbsim().get_default_root_dir())


def bundled_names() -> tuple[str, ...]:
    """Names of the bundled aircraft (folders of ``aircraft/`` holding ``NAME/NAME.xml``)."""
    base = bundled_root() / "aircraft"
    return tuple(sorted(p.name for p in base.iterdir()
                        if p.is_dir() and (p / f"{p.name}.xml").is_file()))


def is_jsbsim_target(target: str) -> bool:
    """True when ``target`` names a JSBSim aircraft: the ``jsbsim:`` prefix, a folder
    holding ``NAME.xml`` with an ``<fdm_config>`` root, or such an XML file."""
    if target.startswith(PREFIX):
        return True
    p = Path(target)
    if p.is_dir():
        p = p / f"{p.name}.xml"
    if p.suffix.lower() != ".xml" or not p.is_file():
        return False
    with open(p, "rb") as fh:
        head = fh.read(4096)
    return b"<fdm_config" in head


def _root_of(xml: Path) -> Path:
    """The JSBSim root for an aircraft file: ``ROOT/aircraft/NAME/NAME.xml`` gives ROOT;
    an aircraft elsewhere uses its own folder's parent chain if it has that shape, else
    the bundled root (for the shared engine files)."""
    folder = xml.parent
    if folder.parent.name == "aircraft":
        return folder.parent.parent
    return bundled_root()


def locate(target: str) -> JSBSimAircraft:
    """Resolve ``jsbsim:NAME`` (case-insensitive against the bundled names), a folder or an
    XML file into a :class:`JSBSimAircraft`; an unknown name lists the bundled ones."""
    if target.startswith(PREFIX):
        name = target[len(PREFIX):].strip()
        names = bundled_names()
        match = [n for n in names if n.lower() == name.lower()]
        if not match:
            raise InputError(f"no JSBSim aircraft named {name!r} is bundled with the installed "
                             f"jsbsim package; bundled: {', '.join(names)}", field="TARGET")
        root = bundled_root()
        return JSBSimAircraft(match[0], root / "aircraft" / match[0] / f"{match[0]}.xml",
                              root, True)
    p = Path(target)
    if p.is_dir():
        p = p / f"{p.name}.xml"
    if not p.is_file():
        raise InputError(f"{target}: no such JSBSim aircraft file or folder (a folder must hold "
                         f"FOLDER_NAME.xml)", field="TARGET")
    p = p.resolve()
    return JSBSimAircraft(p.stem, p, _root_of(p), False)
