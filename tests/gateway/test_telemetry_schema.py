"""The /controller/state schema says what every record holds, and every record of a run holds it.

SCHEMA is the channel's ROS 1 definition (what the capture carries); JSON_SCHEMA describes a record
read back (`state_record`), the form every reader gets."""

import sys
from pathlib import Path

import jsonschema
import pytest

from heavylift.gateway.telemetry import JSON_SCHEMA, SCHEMA, TOPIC, state_record

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "capture"))  # the tests' own ROS 1 reader
from ros1_reference import decode, parse  # noqa: E402


def test_the_schema_is_a_strict_draft_2020_12_schema():
    jsonschema.Draft202012Validator.check_schema(JSON_SCHEMA)
    assert JSON_SCHEMA["$schema"] == "https://json-schema.org/draft/2020-12/schema"
    assert JSON_SCHEMA["required"] == ["cycle", "phase", "mode", "faults"]
    assert JSON_SCHEMA["additionalProperties"] is False
    assert (set(JSON_SCHEMA["dependentRequired"]["q"]) | {"q"} | set(JSON_SCHEMA["required"])
            == set(JSON_SCHEMA["properties"]))


def test_the_wire_definition_has_every_field_of_the_json_schema_and_the_computed_flag():
    names = [name for _type, name, _count in parse(SCHEMA.text)]
    assert names == ["cycle", "phase", "mode", "faults", "computed"] + [
        n for n in JSON_SCHEMA["properties"] if n not in JSON_SCHEMA["required"]]
    assert SCHEMA.name == "heavylift/ControllerState" and SCHEMA.encoding == "ros1msg"


@pytest.fixture(scope="module")
def records(tmp_path_factory):
    """Every /controller/state record of a short simulated run, and the schema its capture carries."""
    from heavylift.gateway.capture import CaptureReader
    from heavylift.gateway.cli import main

    out = tmp_path_factory.mktemp("run")
    assert main(["sim", "--payload", "light", "--duration", "0.2", "--no-plot", "--out", str(out)]) == 0
    with CaptureReader(out / "capture.mcap") as reader:
        got = [(schema, channel, state_record(decode(schema.data.decode(), message.data)),
                state_record(reader.values(schema, channel, message)))
               for schema, channel, message in reader.iter_messages([TOPIC])]
    assert len(got) == 200
    return [(schema, channel, record) for schema, channel, record, _ in got], [read for *_, read in got]


def test_every_record_of_a_run_is_valid_against_the_schema_in_its_capture(records):
    records, read = records
    validator = jsonschema.Draft202012Validator(JSON_SCHEMA)
    for schema, channel, record in records:
        assert (schema.name, schema.encoding, schema.data, channel.message_encoding) == (
            SCHEMA.name, "ros1msg", SCHEMA.data, "ros1")
        assert list(validator.iter_errors(record)) == []
    assert any("q" in record for *_, record in records)  # the cycles with commands are covered too
    assert read == [record for *_, record in records]  # the capture's reader reads what the reference does


@pytest.mark.parametrize("change, error", [
    (lambda r: r.pop("cycle"), "'cycle' is a required property"),
    (lambda r: r.pop("a_hat"), "'a_hat' is a dependency of 'q'"),
    (lambda r: r.update(qq=[1.0]), "Additional properties are not allowed ('qq' was unexpected)"),
    (lambda r: r.update(cycle="7"), "'7' is not of type 'integer'"),
])
def test_a_record_off_the_schema_is_refused(records, change, error):
    record = dict(next(r for *_, r in records[0] if "q" in r))
    change(record)
    messages = [e.message for e in jsonschema.Draft202012Validator(JSON_SCHEMA).iter_errors(record)]
    assert messages == [error]
