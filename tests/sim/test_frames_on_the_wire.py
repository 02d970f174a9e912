"""Every frame the plant and the gateway put on the wire decodes per the DBC, with valid E2E."""

from collections import Counter

from heavylift.dbc import E2EReceiver, E2EStatus, load_protocol
from heavylift.virtual_bus.plant.tasks import TASKS, RepresentativeTask
from heavylift.virtual_bus.rig.runner import SimSetup, Simulation


def test_every_frame_decodes_with_valid_crc_and_counter_on_its_bus():
    proto = load_protocol()
    frames = []
    sim = Simulation(SimSetup(payload="heavy", friction="compensated", seed=2), None,
                     frame_sink=lambda bus, msg: frames.append((bus, msg)))
    sim.attach_operator(RepresentativeTask(TASKS["heavy"](), sim.plant))
    sim.run(1.0)
    sim.close()
    receivers: dict = {}
    seen = Counter()
    for bus, msg in frames:
        assert msg.is_fd and msg.bitrate_switch and not msg.is_extended_id
        decoded = proto.decode_frame(msg.arbitration_id, bytes(msg.data), is_fd=True)
        assert decoded.ok, (bus, hex(msg.arbitration_id), decoded.error)
        assert bus in decoded.codec.buses, (bus, decoded.codec.name)
        seen[decoded.codec.name] += 1
        if decoded.codec.e2e:
            rx = receivers.setdefault((bus, msg.arbitration_id), E2EReceiver(max_delta=1))
            assert rx.check(decoded.values["Counter"]) in (E2EStatus.INITIAL, E2EStatus.OK), (bus, decoded.codec.name)
    # every cyclic message of the design was on the wire
    for codec in proto.messages:
        if codec.send_type != "Event":
            assert seen[codec.name] > 0, codec.name
