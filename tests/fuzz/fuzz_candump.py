"""atheris target: candump log lines (parse_log, parse_frame, and the format round trip).

    python tests/fuzz/fuzz_candump.py -atheris_runs=1000000
"""

import _atheris_main  # noqa: F401

PREFIXES = ["(1436509052.249713) vcan0 ", "(0.000100)  vcan0 ", "(0000000001.250000) can0 ", ""]


def load():
    import heavylift.gateway.capture.candump  # noqa: F401


def TestOneInput(data: bytes) -> None:
    import atheris

    from _fuzzlib import check_parse_frame, check_parse_log

    fdp = atheris.FuzzedDataProvider(data)
    prefix = PREFIXES[fdp.ConsumeIntInRange(0, len(PREFIXES) - 1)]
    text = fdp.ConsumeUnicodeNoSurrogates(fdp.remaining_bytes()) if fdp.ConsumeBool() else \
        fdp.ConsumeBytes(fdp.remaining_bytes()).decode("latin-1")
    check_parse_log("\n".join(prefix + line for line in text.split("\n")))
    check_parse_frame(text)


if __name__ == "__main__":
    _atheris_main.run(load, TestOneInput)
