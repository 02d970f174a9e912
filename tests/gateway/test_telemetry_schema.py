"""The /controller/state schema says what every record holds, and every record of a run holds it."""

import json

import jsonschema
import pytest

from heavylift.gateway.telemetry import SCHEMA, TOPIC


def test_the_schema_is_a_strict_draft_2020_12_schema():
    jsonschema.Draft202012Validator.check_schema(SCHEMA)
    assert SCHEMA["$schema"] == "https://json-schema.org/draft/2020-12/schema"
    assert SCHEMA["required"] == ["cycle", "phase", "mode", "faults"]
    assert SCHEMA["additionalProperties"] is False
    assert set(SCHEMA["dependentRequired"]["q"]) | {"q"} | set(SCHEMA["required"]) == set(SCHEMA["properties"])


@pytest.fixture(scope="module")
def records(tmp_path_factory):
    """Every /controller/state record of a short simulated run, and the schema its capture carries."""
    from heavylift.gateway.capture import CaptureReader
    from heavylift.gateway.cli import main

    out = tmp_path_factory.mktemp("run")
    assert main(["sim", "--payload", "light", "--duration", "0.2", "--no-plot", "--out", str(out)]) == 0
    with CaptureReader(out / "capture.mcap") as reader:
        got = [(json.loads(schema.data), json.loads(message.data))
               for schema, _channel, message in reader.iter_messages([TOPIC])]
    assert len(got) == 200
    return got


def test_every_record_of_a_run_is_valid_against_the_schema_in_its_capture(records):
    validator = jsonschema.Draft202012Validator(SCHEMA)
    for schema, record in records:
        assert schema == SCHEMA
        assert list(validator.iter_errors(record)) == []
    assert any("q" in record for _, record in records)  # the cycles with commands are covered too


@pytest.mark.parametrize("change, error", [
    (lambda r: r.pop("cycle"), "'cycle' is a required property"),
    (lambda r: r.pop("a_hat"), "'a_hat' is a dependency of 'q'"),
    (lambda r: r.update(qq=[1.0]), "Additional properties are not allowed ('qq' was unexpected)"),
    (lambda r: r.update(cycle="7"), "'7' is not of type 'integer'"),
])
def test_a_record_off_the_schema_is_refused(records, change, error):
    record = dict(next(r for _, r in records if "q" in r))
    change(record)
    messages = [e.message for e in jsonschema.Draft202012Validator(SCHEMA).iter_errors(record)]
    assert messages == [error]
