"""The compiled modules: built by the install, selected all or nothing, never stale, and bit-identical
to the pure-Python sources they are compiled from."""

import hashlib
import importlib.machinery
import json
import os
import subprocess
import sys

import pytest

from heavylift.dbc import native

SUFFIX = importlib.machinery.EXTENSION_SUFFIXES[0]


def _python(code: str, **env) -> subprocess.CompletedProcess:
    environ = {k: v for k, v in os.environ.items() if k != native.ENV} | env
    return subprocess.run([sys.executable, "-P", "-c", code], capture_output=True, text=True, cwd="/", env=environ,
                          timeout=300)


def test_the_install_built_every_compiled_module_and_the_process_runs_them():
    """Every .py with a .pxd has its extension, from the source as it is: this process is compiled.
    (It fails where the install could not compile: README's install builds them.)"""
    sources = {native.module_name(s) for s in native.compiled_sources()}
    selection = native.select()
    assert sources, "no module is marked for compiling (a .pxd beside its .py)"
    assert set(selection.modules) == sources and selection.compiled, selection.reason


def test_heavylift_pure_selects_every_source():
    names = sorted(native.module_name(s) for s in native.compiled_sources())
    out = _python("import importlib, json\n"
                  f"names = {names!r}\n"
                  "print(json.dumps([importlib.import_module(n).__file__ for n in names]))", HEAVYLIFT_PURE="1")
    assert out.returncode == 0, out.stderr
    assert all(path.endswith(".py") for path in json.loads(out.stdout)), out.stdout


def _tree(tmp_path, modules):
    """A package root with a compiled module per name: its source, an extension file and a manifest."""
    built = {}
    for name, text in modules.items():
        source = tmp_path / "dbc" / f"{name}.py"
        source.parent.mkdir(parents=True, exist_ok=True)
        source.write_text(text)
        source.with_name(f"{name}{SUFFIX}").write_bytes(b"\x7fELF")
        built[f"heavylift.dbc.{name}"] = hashlib.sha256(text.encode()).hexdigest()
    (tmp_path / "dbc" / native.MANIFEST.name).write_text(json.dumps(built))
    return tmp_path


def test_a_build_from_the_sources_as_they_are_is_selected(tmp_path):
    root = _tree(tmp_path, {"a": "x = 1\n", "b": "y = 2\n"})
    sel = native.decide({}, root)
    assert sel.compiled and sel.modules == ("heavylift.dbc.a", "heavylift.dbc.b")


def test_one_edited_source_sends_the_whole_process_to_the_sources(tmp_path):
    root = _tree(tmp_path, {"a": "x = 1\n", "b": "y = 2\n"})
    (root / "dbc" / "b.py").write_text("y = 3\n")
    sel = native.decide({}, root)
    assert not sel.compiled and sel.reason.startswith("stale: heavylift.dbc.b (source changed)")


def test_an_edited_pxd_sends_the_whole_process_to_the_sources(tmp_path):
    """The .pxd types the compiled module as much as the .py defines it: a build from an older
    .pxd is as stale as one from an older .py."""
    root = _tree(tmp_path, {"a": "x = 1\n"})
    source = root / "dbc" / "a.py"
    source.with_suffix(".pxd").write_text("cdef int x\n")
    (root / "dbc" / native.MANIFEST.name).write_text(json.dumps({"heavylift.dbc.a": native.source_sha256(source)}))
    assert native.decide({}, root).compiled
    source.with_suffix(".pxd").write_text("cdef double x\n")
    sel = native.decide({}, root)
    assert not sel.compiled and sel.reason.startswith("stale: heavylift.dbc.a (source changed)")


def test_a_missing_or_unreadable_manifest_or_extension_is_stale(tmp_path):
    root = _tree(tmp_path, {"a": "x = 1\n"})
    (root / "dbc" / f"a{SUFFIX}").unlink()
    (root / "dbc" / "c.py").write_text("z = 0\n")
    (root / "dbc" / f"c{SUFFIX}").write_bytes(b"")
    assert "heavylift.dbc.c (source changed)" in native.decide({}, root).reason  # c: not in the manifest
    (root / "dbc" / native.MANIFEST.name).write_text("{not json")
    assert native.decide({}, root).reason.startswith("stale: no build manifest")
    assert native.decide({native.ENV: "1"}, root).reason == "HEAVYLIFT_PURE=1"


def _frames(payload: str, tmp_path, **env) -> str:
    """SHA-256 of every raw frame of a short simulated run (bus, time, ID, flags, data)."""
    out = tmp_path / f"{payload}-{'pure' if env else 'compiled'}"
    run = _python(
        "import sys, hashlib\n"
        "from heavylift.gateway.cli import main\n"
        f"assert main(['sim', '--payload', '{payload}', '--duration', '2', '--no-plot', '--out', '{out}']) == 0\n"
        "from heavylift.gateway.capture.reader import CaptureReader\n"
        "from heavylift.dbc.native import select\n"
        "h = hashlib.sha256()\n"
        f"with CaptureReader('{out}/capture.mcap') as r:\n"
        "    for bus, m in r.iter_frames():\n"
        "        h.update(repr((bus, m.timestamp, m.arbitration_id, m.is_fd, m.bitrate_switch, m.is_rx,\n"
        "                       bytes(m.data))).encode())\n"
        "print(select().compiled, h.hexdigest())", **env)
    assert run.returncode == 0, run.stderr[-2000:]
    return run.stdout.split()[-2:]


@pytest.mark.parametrize("payload", ["heavy", "light"])
def test_compiled_and_pure_give_the_same_frames_bit_for_bit(payload, tmp_path):
    compiled = _frames(payload, tmp_path)
    pure = _frames(payload, tmp_path, HEAVYLIFT_PURE="1")
    assert compiled[0] == "True" and pure[0] == "False"
    assert compiled[1] == pure[1]
