"""The package layout: each top-level folder of the repository is a subpackage of `heavylift`.

The folders stay where the design card puts them (dbc/, virtual_bus/, drives/,
control/, gateway/) and install as heavylift.dbc, heavylift.virtual_bus, ...;
`heavylift` itself is a namespace with nothing else in it.
"""
from setuptools import find_packages, setup

FOLDERS = ("dbc", "virtual_bus", "drives", "control", "gateway")

package_dir = {f"heavylift.{folder}": folder for folder in FOLDERS}
packages = [f"heavylift.{folder}" for folder in FOLDERS]
packages += [f"heavylift.{folder}.{sub}" for folder in FOLDERS for sub in find_packages(folder)]

setup(package_dir=package_dir, packages=packages)
