"""The friction file format (gateway/friction_file.py): bit-for-bit round trip, one line per bad file."""

from __future__ import annotations

import math
import struct

import pytest

from heavylift.dbc.machine import load_machine
from heavylift.gateway.friction_file import (DirectFriction, FrictionFile, FrictionFileError, LinearFriction,
                                              PlantSection, format_friction_file, load_friction_file,
                                              write_friction_file)

MACHINE = load_machine()

GOOD = """\
# a plant: comment lines allowed
[drives.LA_A]          # eq. (1)
model = "eq1"
a1 = 0.02
a2 = 1500
a3 = 2.0e4
b2 = -0.3
b3 = 200.0
[drives.DD_J4]
model = "eq2"
a1 = 10.0
a2 = 875.0
a3 = 0.187
a4 = -4e-7
[plant]
form = "lugre"
[plant.lugre]
sigma0 = 1e6
"""


def _bits(x: float) -> bytes:
    return struct.pack("<d", x)


def test_a_file_reads_with_its_defaults_and_kinds(tmp_path):
    path = tmp_path / "plant.toml"
    path.write_text(GOOD)
    ff = load_friction_file(path, MACHINE)
    assert ff.linear == {"LA_A": LinearFriction(a1=0.02, a2=1500.0, a3=2.0e4, b1=1.0, b2=-0.3, b3=200.0)}
    assert isinstance(ff.linear["LA_A"].a2, float)  # an integer in the file is a float here
    assert ff.direct == {"DD_J4": DirectFriction(a1=10.0, a2=875.0, a3=0.187, a4=-4e-7)}
    assert ff.plant == PlantSection(form="lugre", lugre={"sigma0": 1e6})
    assert ff.source == path


def test_a_written_file_reads_back_bit_for_bit(tmp_path):
    # values whose shortest decimal form is long, tiny, huge and negative
    ugly = [0.1 + 0.2, 1 / 3, 5e-324, 1.7976931348623157e308, 123456789.12345679, 2.0 ** -30]
    ff = FrictionFile(
        linear={"LA_A": LinearFriction(ugly[0], ugly[1], ugly[3], 1.0, -0.3, 200.0),
                "LA_J3": LinearFriction(ugly[2], 600.0, ugly[4])},
        direct={"DD_J6": DirectFriction(math.pi, 350.0, ugly[5], -1.3e-6)},
        plant=PlantSection(form="stribeck", stribeck={"static_ratio": 1.5, "v_stribeck": 0.01},
                           drift={"coulomb_ramp": -1e-3, "coulomb_walk": 0.02}))
    path = write_friction_file(tmp_path / "out.toml", ff, header_lines=("written by a test", "second line"))
    text = path.read_text()
    assert text.startswith("# written by a test\n# second line\n")
    back = load_friction_file(path, MACHINE)
    assert back == ff
    for name, params in ff.linear.items():
        for key in ("a1", "a2", "a3", "b1", "b2", "b3"):
            assert _bits(getattr(back.linear[name], key)) == _bits(getattr(params, key))
    assert _bits(back.direct["DD_J6"].a4) == _bits(-1.3e-6)
    # writing what was read gives the same bytes
    assert format_friction_file(back, ("written by a test", "second line")) == text
    assert [p.name for p in tmp_path.iterdir()] == ["out.toml"]  # no temporary file left behind


def test_writing_replaces_a_file_whole(tmp_path):
    path = tmp_path / "f.toml"
    path.write_text("old contents that are not toml [[[")
    write_friction_file(path, FrictionFile({}, {"DD_J5": DirectFriction(1.0, 2.0, 3.0, 4.0)}))
    assert load_friction_file(path, MACHINE).direct["DD_J5"] == DirectFriction(1.0, 2.0, 3.0, 4.0)


def test_writing_a_non_finite_value_is_refused(tmp_path):
    with pytest.raises(FrictionFileError, match=r"drives.DD_J5.a2: expected a finite number"):
        write_friction_file(tmp_path / "f.toml", FrictionFile({}, {"DD_J5": DirectFriction(1.0, math.inf, 3.0, 4.0)}))
    assert not any(tmp_path.iterdir())


EQ2 = '[drives.DD_J4]\nmodel = "eq2"\na1 = 10.0\na2 = 875.0\na3 = 0.187\na4 = -4e-7\n'

BAD = {
    "unknown drive": ('[drives.DD_J7]\nmodel = "eq2"\na1 = 1\na2 = 1\na3 = 1\na4 = 0\n',
                      r"drives.DD_J7: unknown drive 'DD_J7'; expected one of the machine's drives"),
    "wrong kind": ('[drives.LA_B]\nmodel = "eq2"\na1 = 1\na2 = 1\na3 = 1\na4 = 0\n',
                   r"drives.LA_B.model: LA_B is a linear_actuator, expected model = 'eq1', got 'eq2'"),
    "unknown model": ('[drives.LA_B]\nmodel = "eq9"\n', r"drives.LA_B.model: expected one of \['eq1', 'eq2'\]"),
    "no model": ('[drives.LA_B]\na1 = 1\n', r"drives.LA_B.model: missing; expected model = 'eq1'"),
    "missing key": (EQ2.replace("a3 = 0.187\n", ""), r"drives.DD_J4.a3: missing; expected a number"),
    "unknown key": (EQ2 + "a5 = 1.0\n", r"drives.DD_J4.a5: unknown key; expected \['a1', 'a2', 'a3', 'a4'\]"),
    "non-number": (EQ2.replace("a2 = 875.0", 'a2 = "875"'), r"drives.DD_J4.a2: expected a number, got '875'"),
    "boolean": (EQ2.replace("a2 = 875.0", "a2 = true"), r"drives.DD_J4.a2: expected a number, got True"),
    "nan": (EQ2.replace("a2 = 875.0", "a2 = nan"), r"drives.DD_J4.a2: expected a finite number"),
    "negative level": (EQ2.replace("a2 = 875.0", "a2 = -875.0"), r"drives.DD_J4.a2: expected a level >= 0, got -875.0"),
    "negative slope": ('[drives.LA_A]\nmodel = "eq1"\na1 = -0.02\na2 = 1500.0\na3 = 2e4\n',
                       r"drives.LA_A.a1: expected a level >= 0"),
    "drive not a table": ('drives = 3\n', r"drives: expected a table, got 3"),
    "unknown table": ('[friction]\nx = 1\n', r"friction: unknown table; expected \[drives.<name>\] or \[plant\]"),
    "unknown form": ('[plant]\nform = "coulomb"\n',
                     r"plant.form: expected one of \['paper', 'stribeck', 'lugre', 'none'\], got 'coulomb'"),
    "unknown plant table": ('[plant.wear]\nx = 1\n', r"plant.wear: unknown key; expected form or tables"),
    "plant non-number": ('[plant.drift]\ncoulomb_ramp = "fast"\n',
                         r"plant.drift.coulomb_ramp: expected a number, got 'fast'"),
    "toml syntax": (EQ2 + "a4 = = 3\n", r"not valid TOML: .*line 7.*; expected a TOML friction file"),
    "duplicate key": (EQ2 + "a4 = 3.0\n", r"not valid TOML: .*line 7"),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_a_bad_file_gives_one_line_naming_file_key_and_expectation(tmp_path, case):
    text, message = BAD[case]
    path = tmp_path / "bad.toml"
    path.write_text(text)
    with pytest.raises(FrictionFileError) as info:
        load_friction_file(path, MACHINE)
    line = str(info.value)
    assert "\n" not in line
    assert line.startswith(str(path))
    assert "expected" in line
    assert __import__("re").search(message, line), line


def test_a_missing_file_gives_one_line(tmp_path):
    with pytest.raises(FrictionFileError, match=r"nope.toml: cannot read \(No such file or directory\); expected"):
        load_friction_file(tmp_path / "nope.toml", MACHINE)
