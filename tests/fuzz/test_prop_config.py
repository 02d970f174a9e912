"""The config loader: arbitrary TOML-like documents -> GatewayConfig within every
declared range, or a ConfigError naming the key; never another exception."""

import datetime

from hypothesis import given
from hypothesis import strategies as st

from _fuzzlib import FUZZ_SETTINGS, check_load_config, check_parse_config, tmp_dir

KEYS = {
    "buses": ["base", "end", "tool", "middle"],
    "controller": ["payload", "rate_hz", "friction", "bandwidth_hz", "damping_ratio", "model", "gain"],
    "limits": ["joint_speed", "cartesian_speed_m_s", "cartesian_rate_rad_s", "force_setpoint_n",
               "torque_setpoint_nm"],
    "supervision": ["heartbeat_timeout_s", "feedback_stale_cycles", "hold_before_disable_s", "startup_timeout_s",
                    "max_e2e_errors_per_s"],
    "capture": ["path", "dir"],
}

scalars = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True), st.floats(0, 2000), st.integers(), st.integers(-10, 2000),
    st.integers(10**300, 10**5000), st.booleans(), st.text(max_size=12),
    st.sampled_from(["heavy", "light", "none", "compensated", "socketcan:can0", "heavylift:base", ":", "x:"]),
    st.datetimes(), st.dates(), st.times(),
)
values = st.recursive(scalars, lambda inner: st.one_of(st.lists(inner, max_size=7),
                                                       st.dictionaries(st.text(max_size=5), inner, max_size=3)),
                      max_leaves=12)


@st.composite
def documents(draw):
    doc = {}
    for section in draw(st.lists(st.sampled_from(list(KEYS) + ["gains", "x"]), max_size=4, unique=True)):
        if section in KEYS and draw(st.integers(0, 5)):
            table = {}
            for key in draw(st.lists(st.sampled_from(KEYS[section]), max_size=4, unique=True)):
                if key == "joint_speed" and draw(st.booleans()):
                    table[key] = draw(st.lists(st.one_of(st.floats(0.001, 5), scalars), min_size=5, max_size=7))
                else:
                    table[key] = draw(values)
            doc[section] = table
        else:
            doc[section] = draw(values)
    return doc


@FUZZ_SETTINGS
@given(documents())
def test_parse_config_of_arbitrary_documents(doc):
    check_parse_config(doc)


@FUZZ_SETTINGS
@given(st.one_of(st.none(), st.lists(st.integers(), max_size=2), st.text(max_size=4), st.integers()))
def test_parse_config_of_a_non_table(doc):
    from heavylift.gateway.config import ConfigError, parse_config

    try:
        parse_config(doc)
    except ConfigError:
        pass


def _toml_value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return {"nan": "nan", "inf": "inf", "-inf": "-inf"}.get(repr(v), repr(v))
    if isinstance(v, int):
        return str(v) if abs(v) < 10**4000 else "0x" + "f" * 5000
    if isinstance(v, (datetime.datetime, datetime.date, datetime.time)):
        return v.isoformat()
    if isinstance(v, list):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f'"{k}" = {_toml_value(x)}' for k, x in v.items()) + "}"
    return '"' + v.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'


@st.composite
def toml_texts(draw):
    doc = draw(documents())
    text = "".join(f"[{s}]\n" + "".join(f"{k} = {_toml_value(v)}\n" for k, v in t.items())
                   if isinstance(t, dict) else f"{s} = {_toml_value(t)}\n" for s, t in doc.items())
    raw = text.encode("utf-8", "surrogatepass")
    mutation = draw(st.integers(0, 4))
    if mutation == 1 and raw:
        i = draw(st.integers(0, len(raw) - 1))
        raw = raw[:i] + draw(st.binary(min_size=1, max_size=3)) + raw[i + 1:]
    elif mutation == 2:
        raw = raw[: draw(st.integers(0, len(raw)))]
    elif mutation == 3:
        depth = draw(st.integers(1, 3000))
        raw += b"deep = " + b"[" * depth + b"]" * depth + b"\n"
    return raw


@FUZZ_SETTINGS
@given(st.one_of(toml_texts(), st.binary(max_size=60)))
def test_load_config_of_arbitrary_files(raw):
    check_load_config(raw, WORK)


WORK = tmp_dir()
