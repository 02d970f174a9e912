"""The installed distribution, the vessel's daemon and the import structure of the tree."""

import ast
import importlib.metadata
import json
import os
import pkgutil
import subprocess
import sys
from pathlib import Path

import heavylift.dbc
from tests.import_graph import import_cycles

REPO = Path(heavylift.dbc.__file__).resolve().parents[1]
FOLDERS = ("dbc", "virtual_bus", "drives", "control", "gateway")


def _run(code: str) -> subprocess.CompletedProcess:
    """Python in a fresh process, outside the repository, without the script's folder on sys.path (-P)."""
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    return subprocess.run([sys.executable, "-P", "-c", code], capture_output=True, text=True, cwd="/", env=env,
                          timeout=120)


def test_the_distribution_installs_one_top_level_import_name():
    """The installed distribution's own files (read from outside the checkout, whose build
    metadata would otherwise be found first): every import name it installs is heavylift's."""
    out = _run("import importlib.metadata as m, json\n"
               "d = m.distribution('heavylift')\n"
               "files = [str(f) for f in d.files or ()]\n"
               "finder = [f for f in files if f.startswith('__editable__') and f.endswith('_finder.py')]\n"
               "print(json.dumps({'top_level': d.read_text('top_level.txt'), 'files': files,\n"
               "                  'finder': open(d.locate_file(finder[0])).read() if finder else None}))")
    assert out.returncode == 0, out.stderr
    info = json.loads(out.stdout)
    assert info["top_level"].split() == ["heavylift"]
    if info["finder"] is not None:  # an editable install: the finder maps import names to the folders
        text = info["finder"]
        mapping = ast.literal_eval(text.split("MAPPING: dict[str, str] = ", 1)[1].split("\n", 1)[0])
        namespaces = ast.literal_eval(text.split("NAMESPACES: dict[str, list[str]] = ", 1)[1].split("\n", 1)[0])
        assert sorted(mapping) == sorted(f"heavylift.{f}" for f in FOLDERS)
        assert list(namespaces) == ["heavylift"]
    else:  # a wheel's files: everything importable lives under heavylift/
        tops = {f.split("/", 1)[0] for f in info["files"] if not f.startswith("..") and "/" in f
                and not f.split("/", 1)[0].endswith((".dist-info", ".data"))}
        assert tops == {"heavylift"}, tops


def test_import_control_finds_nothing_of_ours():
    out = _run("import importlib.util as u\n"
               "for name in ('control', 'dbc', 'drives', 'gateway', 'virtual_bus'):\n"
               "    spec = u.find_spec(name)\n"
               "    print(name, spec.origin if spec else None)")
    assert out.returncode == 0, out.stderr
    for line in out.stdout.splitlines():
        name, origin = line.split(" ", 1)
        assert origin == "None" or str(REPO) not in origin, line


def test_the_interface_and_file_plugins_and_the_command_are_found_by_their_entry_points():
    groups = {"can.interface": "heavylift", "can.io.message_writer": ".mcap", "can.io.message_reader": ".mcap",
              "console_scripts": "heavylift"}
    for group, name in groups.items():
        (entry,) = importlib.metadata.entry_points(group=group, name=name)
        assert entry.value.startswith("heavylift."), entry
        entry.load()


def test_the_daemon_imports_and_builds_without_mujoco():
    """What runs on the vessel needs no simulator: MuJoCo made unimportable, the daemon still
    imports, builds its controller and cycle, and the command line still parses."""
    out = _run(
        "import sys\n"
        "sys.modules['mujoco'] = None  # import mujoco now raises ImportError\n"
        "from heavylift.dbc import load_protocol\n"
        "from heavylift.dbc.machine import load_machine\n"
        "from heavylift.gateway.config import GatewayConfig\n"
        "from heavylift.gateway.controller_setup import build_controller\n"
        "from heavylift.gateway.cycle import GatewayCycle\n"
        "from heavylift.gateway.daemon import GatewayDaemon\n"
        "from heavylift.gateway import cli\n"
        "machine, config = load_machine(), GatewayConfig()\n"
        "cycle = GatewayCycle(load_protocol(), machine, config, build_controller(config, machine))\n"
        "GatewayDaemon(cycle, {})\n"
        "print(sorted(m for m in sys.modules if m.startswith('heavylift.virtual_bus')))\n"
        f"cli.build_parser().parse_args(['gateway', '--check-config', {str(REPO / 'gateway/deploy/heavylift.toml')!r}])\n")
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "[]", out.stdout  # the daemon itself loads nothing of the simulated vessel


def _module_name(path: Path) -> str:
    rel = path.relative_to(REPO).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(["heavylift", *parts])


def _imports(path: Path, module: str) -> set[str]:
    """Every heavylift module a file imports, at module level or inside a function."""
    tree = ast.parse(path.read_text(encoding="utf-8"), str(path))
    package = module if path.name == "__init__.py" else module.rsplit(".", 1)[0]
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                up = package.split(".")[:len(package.split(".")) - node.level + 1]
                base = ".".join(up + ([base] if base else []))
            out.add(base)
            out |= {f"{base}.{a.name}" for a in node.names}
    return {m for m in out if m.startswith("heavylift.")}


def test_no_import_circle_in_the_tree():
    files = {_module_name(p): p for f in FOLDERS for p in (REPO / f).rglob("*.py")}
    graph = {m: {i for i in _imports(p, m) if i in files and i != m} for m, p in files.items()}
    # a package's __init__ importing its own modules is the package, not a circle
    graph = {m: {i for i in deps if not (m == i.rsplit(".", 1)[0] or i.startswith(m + "."))} for m, deps in graph.items()}
    circles = import_cycles(graph)
    assert not circles, circles


def test_the_gateway_never_imports_the_simulated_vessel():
    for path in (REPO / "gateway").rglob("*.py"):
        bad = {i for i in _imports(path, _module_name(path)) if i.startswith("heavylift.virtual_bus")}
        assert not bad, (path, bad)
