"""The channels of a capture: topic, schema and metadata of each kind, one definition for every sink.

The MCAP writer and the live view (`gateway.live`) build their channels here, so a Foxglove
layout made on a file works on a live machine and the other way round.
"""

from __future__ import annotations

from heavylift.gateway.capture import raw_frame, ros1, topics
from heavylift.gateway.capture.segment import ChannelSpec
from heavylift.gateway.capture.signal_schema import schema_bytes
from heavylift.gateway.capture.telemetry_schema import infer_schema


def raw_spec(bus: str, source: str | None = None) -> ChannelSpec:
    """`/can/<bus>/raw`: every frame of the bus (`raw_frame`'s ROS 1 layout)."""
    if not isinstance(bus, str) or not bus:
        raise ValueError(f"bus names are non-empty strings, got {bus!r}")
    meta = {topics.KIND_KEY: topics.RAW_KIND, topics.BUS_KEY: bus}
    if source is not None:
        meta[topics.SOURCE_KEY] = source
    return ChannelSpec(topics.raw_topic(bus), raw_frame.SCHEMA_NAME, raw_frame.RAW_FRAME_SCHEMA_BYTES, meta,
                       raw_frame.MESSAGE_ENCODING, raw_frame.SCHEMA_ENCODING)


def decoded_spec(bus: str, plan) -> ChannelSpec:
    """`/can/<bus>/<MESSAGE>`: the DBC message of `plan` (signal_plan) decoded, ROS 1."""
    meta = {topics.KIND_KEY: topics.DECODED_KIND, topics.BUS_KEY: bus, topics.MESSAGE_KEY: plan.name,
            "frame_id": str(plan.frame_id)}
    return ChannelSpec(topics.decoded_topic(bus, plan.name), plan.schema.name, plan.schema.data, meta,
                       ros1.MESSAGE_ENCODING, plan.schema.encoding)


def telemetry_spec(topic: str, values, schema) -> ChannelSpec:
    """A telemetry topic: ROS 1 for a `ros1.MessageSchema` (records arrive encoded), else JSON with
    `schema` (a JSON schema; inferred from the first record `values` when None)."""
    meta = {topics.KIND_KEY: topics.TELEMETRY_KIND}
    if isinstance(schema, ros1.MessageSchema):
        return ChannelSpec(topic, schema.name, schema.data, meta, ros1.MESSAGE_ENCODING, schema.encoding)
    if schema is None:
        schema = infer_schema(topic, values)
    name = schema.get("title") or f"heavylift.telemetry{topic.replace('/', '.')}"
    return ChannelSpec(topic, name, schema_bytes(schema), meta)


def is_json(spec: ChannelSpec) -> bool:
    return spec.message_encoding == "json"
