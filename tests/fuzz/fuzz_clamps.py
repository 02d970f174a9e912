"""atheris target: operator setpoints (FrameBuilder.setpoints) and plant sensor
samples (sensor_nodes): any float in, a frame within the DBC range out.

    python tests/fuzz/fuzz_clamps.py -atheris_runs=1000000
"""

import _atheris_main  # noqa: F401

DRIVES = ["LA_A", "LA_B", "LA_J3", "DD_J4", "DD_J5", "DD_J6"]
KINDS = ["imu", "joystick", "ft", "handle"]


def load():
    from _fuzzlib import protocol

    import heavylift.gateway.frames  # noqa: F401
    import heavylift.virtual_bus.plant.sensor_nodes  # noqa: F401

    protocol()


def TestOneInput(data: bytes) -> None:
    import atheris

    from _fuzzlib import check_sensor_node, check_setpoints

    fdp = atheris.FuzzedDataProvider(data)
    if fdp.ConsumeBool():
        setpoints = {DRIVES[fdp.ConsumeIntInRange(0, 5)]: fdp.ConsumeFloat() for _ in range(fdp.ConsumeIntInRange(1, 6))}
        check_setpoints(fdp.ConsumeFloatInRange(1.0, 400_000.0), fdp.ConsumeFloatInRange(1.0, 50_000.0), setpoints,
                        fdp.ConsumeIntInRange(0, 2))
    else:
        kind = KINDS[fdp.ConsumeIntInRange(0, 3)]
        values = [fdp.ConsumeFloat() for _ in range(6)]
        check_sensor_node(kind, values, (fdp.ConsumeIntInRange(-3, 10), fdp.ConsumeBool(), fdp.ConsumeBool(),
                                         fdp.ConsumeBool()))


if __name__ == "__main__":
    _atheris_main.run(load, TestOneInput)
