"""atheris target: SocketCAN can_frame / canfd_frame unpack (and re-pack).

    python tests/fuzz/fuzz_socketcan_frame.py -atheris_runs=1000000
"""

import _atheris_main  # noqa: F401


def load():
    import heavylift.virtual_bus.socketcan_frame  # noqa: F401


def TestOneInput(data: bytes) -> None:
    from _fuzzlib import check_unpack_frame

    if data[:1] == b"\x00" and len(data) > 1:  # steer most inputs to the two struct sizes
        body = data[1:]
        data = (body * (72 // len(body) + 1))[: 16 if len(body) < 40 else 72]
    check_unpack_frame(data)


if __name__ == "__main__":
    _atheris_main.run(load, TestOneInput)
