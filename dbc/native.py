"""Which implementation of heavylift's compiled modules a process runs.

Some modules are compiled with Cython in pure-Python mode: the `.py` is the
source, the `.pxd` beside it types its classes, and the build places an
extension module next to the `.py` (setup.py). Python would import an
extension in preference to its source, so a process decides once, on the first
heavylift import, and the rule is all or nothing:

- compiled, when every extension found was built from its `.py` as it is now
  (the build writes each source's SHA-256 into `_compiled.json` beside this file);
- the pure-Python sources otherwise: with HEAVYLIFT_PURE=1, when the build is
  missing or incomplete, or when any source changed after the build (said once on
  stderr, with the command that rebuilds). A stale extension never runs in place
  of an edited source, and compiled and pure modules are never mixed.

Never compiled itself: it has to run before any compiled module is imported.
"""

from __future__ import annotations

import hashlib
import importlib.machinery
import importlib.util
import json
import os
import sys
from dataclasses import dataclass
from pathlib import Path

FOLDERS = ("dbc", "virtual_bus", "drives", "control", "gateway")  # heavylift's packages, each a top-level folder
MANIFEST = Path(__file__).with_name("_compiled.json")
ENV = "HEAVYLIFT_PURE"
REBUILD = "pip install -e . (or pip install .) rebuilds them"
_ROOT = Path(__file__).resolve().parents[1]  # the folder holding dbc/, virtual_bus/, ...: the heavylift package


@dataclass(frozen=True)
class Selection:
    compiled: bool  # the process runs the compiled modules
    reason: str  # why: "compiled", "HEAVYLIFT_PURE=1", "not built", "stale: ..."
    modules: tuple[str, ...]  # the modules that have an extension (compiled or not)


def source_sha256(path: Path) -> str:
    """What the build records of a compiled module's source, and what is compared at import:
    the .py and the .pxd beside it, since both define the compiled module."""
    digest = hashlib.sha256(path.read_bytes())
    pxd = path.with_suffix(".pxd")
    if pxd.is_file():
        digest.update(b"\0pxd\0" + pxd.read_bytes())
    return digest.hexdigest()


def module_name(source: Path, root: Path = _ROOT) -> str:
    """heavylift.<folder>.<...> of a source file under the package root."""
    return "heavylift." + ".".join(source.relative_to(root).with_suffix("").parts)


def compiled_sources(root: Path = _ROOT) -> list[Path]:
    """The modules that are compiled: every .py with a .pxd beside it."""
    return sorted(pxd.with_suffix(".py") for folder in FOLDERS for pxd in (root / folder).rglob("*.pxd")
                  if pxd.with_suffix(".py").is_file())


def _extensions(root: Path = _ROOT) -> dict[str, Path]:
    """{module name: its source .py} for every extension module next to a heavylift source."""
    found = {}
    for suffix in importlib.machinery.EXTENSION_SUFFIXES:
        for folder in FOLDERS:
            for ext in (root / folder).rglob(f"*{suffix}"):
                source = ext.with_name(ext.name[: -len(suffix)] + ".py")
                if source.is_file():
                    found[module_name(source, root)] = source
    return found


def decide(environ=os.environ, root: Path = _ROOT) -> Selection:
    """The rule above, on the files under the package root as they are now."""
    modules = _extensions(root)
    names = tuple(sorted(modules))
    if environ.get(ENV, "") not in ("", "0"):
        return Selection(False, f"{ENV}={environ[ENV]}", names)
    if not modules:
        return Selection(False, "not built", names)
    try:
        built = json.loads((root / "dbc" / MANIFEST.name).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return Selection(False, f"stale: no build manifest {MANIFEST.name}; {REBUILD}", names)
    stale = [m for m, source in modules.items() if built.get(m) != source_sha256(source)]
    missing = [m for m in built if m not in modules]
    if stale or missing:
        what = ", ".join([f"{m} (source changed)" for m in stale] + [f"{m} (not built)" for m in missing])
        return Selection(False, f"stale: {what}; {REBUILD}", names)
    return Selection(True, "compiled", names)


class _Sources:
    """A meta-path finder that serves the .py source of each module that also has an extension."""

    def __init__(self, sources: dict[str, Path]):
        self.sources = sources

    def find_spec(self, fullname, path=None, target=None):
        source = self.sources.get(fullname)
        if source is None:
            return None
        return importlib.util.spec_from_file_location(fullname, source)


_selection: Selection | None = None


def select() -> Selection:
    """Decide for this process (once; every heavylift package calls this before its modules load)."""
    global _selection  # the import system is process-wide: so is the one decision about it
    if _selection is None:
        _selection = decide()
        if not _selection.compiled and _selection.modules:
            sys.meta_path.insert(0, _Sources(_extensions()))
            if _selection.reason.startswith("stale"):
                print(f"heavylift: running the pure-Python modules: compiled ones are {_selection.reason}",
                      file=sys.stderr)
    return _selection
