"""atheris target: the config loader (load_config on arbitrary file bytes, and
parse_config on documents built from the input).

    python tests/fuzz/fuzz_config.py -atheris_runs=1000000
"""

import _atheris_main  # noqa: F401

WORK = None
SECTIONS = {
    "buses": ["base", "end", "tool", "x"],
    "controller": ["payload", "rate_hz", "friction", "bandwidth_hz", "damping_ratio", "model"],
    "limits": ["joint_speed", "cartesian_speed_m_s", "cartesian_rate_rad_s", "force_setpoint_n", "torque_setpoint_nm"],
    "supervision": ["heartbeat_timeout_s", "feedback_stale_cycles", "hold_before_disable_s", "startup_timeout_s",
                    "max_e2e_errors_per_s"],
    "capture": ["path"],
    "other": ["x"],
}


def load():
    global WORK
    from _fuzzlib import tmp_dir

    import heavylift.gateway.config  # noqa: F401

    WORK = tmp_dir()


def _value(fdp, depth=0):
    kind = fdp.ConsumeIntInRange(0, 8 if depth < 3 else 5)
    if kind == 0:
        return fdp.ConsumeFloat()
    if kind == 1:
        return fdp.ConsumeInt(fdp.ConsumeIntInRange(1, 600))  # up to 4800-bit ints
    if kind == 2:
        return fdp.ConsumeBool()
    if kind == 3:
        return fdp.ConsumeUnicodeNoSurrogates(8)
    if kind == 4:
        return ["heavy", "light", "none", "compensated", "socketcan:can0", ":x"][fdp.ConsumeIntInRange(0, 5)]
    if kind == 5:
        return fdp.ConsumeFloatInRange(-10.0, 2000.0)
    if kind in (6, 7):
        return [_value(fdp, depth + 1) for _ in range(fdp.ConsumeIntInRange(0, 7))]
    return {fdp.ConsumeUnicodeNoSurrogates(4): _value(fdp, depth + 1) for _ in range(fdp.ConsumeIntInRange(0, 3))}


def TestOneInput(data: bytes) -> None:
    import atheris

    from _fuzzlib import check_load_config, check_parse_config

    fdp = atheris.FuzzedDataProvider(data)
    if fdp.ConsumeBool():
        check_load_config(fdp.ConsumeBytes(fdp.remaining_bytes()), WORK)
        return
    doc = {}
    names = list(SECTIONS)
    for _ in range(fdp.ConsumeIntInRange(0, 4)):
        section = names[fdp.ConsumeIntInRange(0, len(names) - 1)]
        if fdp.ConsumeIntInRange(0, 7):
            keys = SECTIONS[section]
            doc[section] = {keys[fdp.ConsumeIntInRange(0, len(keys) - 1)]: _value(fdp)
                            for _ in range(fdp.ConsumeIntInRange(0, 4))}
        else:
            doc[section] = _value(fdp)
    check_parse_config(doc)


if __name__ == "__main__":
    _atheris_main.run(load, TestOneInput)
