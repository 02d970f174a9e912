"""The package layout and its compiled modules.

Each top-level folder (dbc/, virtual_bus/, drives/, control/, gateway/) installs as
a subpackage of `heavylift`, a namespace with nothing else in it.

A module with a `.pxd` beside its `.py` is compiled with Cython in pure-Python
mode: the `.py` stays the source that runs as it is (HEAVYLIFT_PURE=1, or
without a C compiler), the `.pxd` types its classes and locals. The build writes
each compiled source's SHA-256 to dbc/_compiled.json; heavylift.dbc.native
compares it at import, so an edited source is never shadowed by a stale build.
C is compiled as CPython computes: no -ffast-math, no FMA contraction
(-ffp-contract=off), no -march=native, so both paths give the same bits.
"""
import importlib.util
import json
import os
import sys
from pathlib import Path

from setuptools import Extension, find_packages, setup
from setuptools.command.build_ext import build_ext

HERE = Path(__file__).resolve().parent
_spec = importlib.util.spec_from_file_location("heavylift_native", HERE / "dbc" / "native.py")
native = sys.modules[_spec.name] = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(native)

package_dir = {f"heavylift.{folder}": folder for folder in native.FOLDERS}
packages = [f"heavylift.{folder}" for folder in native.FOLDERS]
packages += [f"heavylift.{folder}.{sub}" for folder in native.FOLDERS for sub in find_packages(folder)]

COMPILE_ARGS = ["-O2", "-ffp-contract=off", "-fno-strict-aliasing"]
DIRECTIVES = {"language_level": 3, "annotation_typing": False, "boundscheck": False, "wraparound": False, "initializedcheck": False,
              "cdivision": False, "embedsignature": True}


def _staged_include_path() -> str:
    """A tree build/cython/heavylift/<folder> -> <folder>, so that `cimport heavylift.x.y` finds the .pxd
    files of folders that install under another name."""
    stage = HERE / "build" / "cython" / "heavylift"
    stage.mkdir(parents=True, exist_ok=True)
    for folder in native.FOLDERS:
        link = stage / folder
        if not link.exists():
            link.symlink_to(HERE / folder, target_is_directory=True)
    return str(stage.parent)


SOURCES = {native.module_name(s, HERE): s for s in native.compiled_sources(HERE)}


def extensions() -> list:
    if os.environ.get(native.ENV, "") not in ("", "0"):
        return []  # HEAVYLIFT_PURE=1 at build time: the pure-Python package, nothing compiled
    try:
        from Cython.Build import cythonize
    except ImportError:
        print("heavylift: Cython not available, building the pure-Python package", file=sys.stderr)
        return []
    exts = [Extension(name, [str(source.relative_to(HERE))], extra_compile_args=COMPILE_ARGS, optional=True)
            for name, source in SOURCES.items()]
    return cythonize(exts, include_path=[_staged_include_path()], compiler_directives=DIRECTIVES, quiet=True)


class BuildExt(build_ext):
    """build_ext, then the manifest of what was compiled from which source (see heavylift.dbc.native)."""

    def run(self):
        super().run()
        built = {ext.name: native.source_sha256(SOURCES[ext.name]) for ext in self.extensions
                 if Path(self.get_ext_fullpath(ext.name)).is_file()}
        target = (HERE / "dbc" if self.inplace else Path(self.build_lib) / "heavylift" / "dbc") / native.MANIFEST.name
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_text(json.dumps(built, indent=1, sort_keys=True) + "\n", encoding="utf-8")


setup(package_dir=package_dir, packages=packages, ext_modules=extensions(), cmdclass={"build_ext": BuildExt})
