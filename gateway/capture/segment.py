"""One MCAP output file of a capture: header, metadata, DBC attachment, channels.

Owned by the capture's writer thread only (the MCAP writer is not thread safe).
Channels are registered lazily per file from a catalogue, so a rotated file is
self-contained. The file is written by `mcap_file.McapFileWriter` (mcap's record
classes plus a chunk built in place): the capture's recorder writes frames into
its `chunk`, everything else goes through `add_message`.

Naming (the project rule: a capture loses no data, so it never replaces a file):
a segment is created with O_EXCL (`open(path, "xb")`), so an existing file is
never truncated, not even one that appeared a moment ago. The writer picks the
names: a rotating capture of `DIR/NAME.mcap` writes `DIR/NAME-0001.mcap`,
`NAME-0002.mcap`, ... numbered on after the highest index already in DIR
(`next_rotated_index`), so a restarted gateway continues the series; a
single-file capture whose file exists first moves it aside to `NAME.1.mcap`,
`NAME.2.mcap`, ... (`set_aside`: the next free number, the highest the most
recent), so `NAME.mcap` is always the latest run's.
"""

from __future__ import annotations

import errno
import os
import re
import time
from dataclasses import dataclass, field
from pathlib import Path

from heavylift.gateway.capture.mcap_file import COMPRESSIONS, McapFileWriter


@dataclass(frozen=True)
class ChannelSpec:
    topic: str
    schema_name: str
    schema_data: bytes
    metadata: dict = field(default_factory=dict)
    message_encoding: str = "json"
    schema_encoding: str = "jsonschema"


@dataclass(frozen=True)
class Attachment:
    name: str
    media_type: str
    data: bytes


def rotated_path(base: Path, index: int) -> Path:
    """File `index` (1, 2, ...) of the rotated series of `base`: NAME-0001.mcap (more digits past 9999)."""
    return base.with_name(f"{base.stem}-{index:04d}{base.suffix or '.mcap'}")


def _numbered(base: Path, separator: str, suffix: str, digits: str) -> dict[int, Path]:
    """Index -> path of the files `<stem><separator><index><suffix>` next to `base`."""
    pattern = re.compile(re.escape(base.stem + separator) + f"({digits})" + re.escape(suffix))
    try:
        names = os.listdir(base.parent)
    except FileNotFoundError:  # the directory is made when the first file is
        return {}
    found = {}
    for name in names:
        m = pattern.fullmatch(name)
        if m:
            found[int(m.group(1))] = base.with_name(name)
    return found


def _rotated(base: str | Path) -> dict[int, Path]:
    base = Path(base)
    return _numbered(base, "-", base.suffix or ".mcap", r"[0-9]{4,}")


def rotated_files(base: str | Path) -> list[Path]:
    """The rotated series of `base` in the directory, in index order (numerically: 10000 after 9999)."""
    found = _rotated(base)
    return [found[i] for i in sorted(found)]


def next_rotated_index(base: str | Path) -> int:
    """One past the highest index of `base`'s rotated series in the directory (1 if there is none)."""
    return max(_rotated(base), default=0) + 1


def set_aside(path: str | Path) -> Path | None:
    """Move an existing file `path` out of the way, to `<stem>.<N><suffix>` with N one past the highest
    such number there; never replacing a file. Returns where it went (None: there was no file)."""
    path = Path(path)
    if not os.path.lexists(path):
        return None
    if os.path.isdir(path) and not os.path.islink(path):
        raise IsADirectoryError(errno.EISDIR, "a directory, not a capture file", str(path))
    n = max(_numbered(path, ".", path.suffix, "[0-9]+"), default=0)
    while True:
        n += 1
        aside = path.with_name(f"{path.stem}.{n}{path.suffix}")
        try:  # a hard link fails if `aside` exists (rename would replace it), then the old name goes
            os.link(path, aside, follow_symlinks=False)
        except FileExistsError:
            continue
        except OSError as exc:  # a file system without hard links (FAT, some network mounts)
            if exc.errno not in (errno.EPERM, errno.ENOTSUP, errno.EOPNOTSUPP, errno.EXDEV, errno.EMLINK):
                raise
            if os.path.lexists(aside):
                continue
            os.rename(path, aside)
            return aside
        os.unlink(path)
        return aside


class Segment:
    """An open MCAP file; `channel(key, spec)` gives the file's channel ID for a key.

    The file is created, never replaced: `FileExistsError` if `path` exists.
    `channel_ids` is the key -> ID map of channels registered so far in this file.
    """

    def __init__(self, path: Path, *, chunk_size: int, compression: str, library: str,
                 metadata: dict[str, dict[str, str]], attachments: tuple[Attachment, ...]):
        if compression not in COMPRESSIONS:
            raise ValueError(f"compression must be one of {sorted(COMPRESSIONS)}, not {compression!r}")
        self.path = path
        path.parent.mkdir(parents=True, exist_ok=True)
        self._stream = open(path, "xb")  # O_EXCL: never truncates a file, even one created a moment ago
        self._mcap = McapFileWriter(self._stream, chunk_size=chunk_size, compression=compression)
        self._mcap.start(profile="", library=library)
        now = time.time_ns()
        for name, record in metadata.items():
            self._mcap.add_metadata(name, record)
        for a in attachments:
            self._mcap.add_attachment(create_time=now, log_time=now, name=a.name, media_type=a.media_type, data=a.data)
        self._schemas: dict[tuple[str, bytes], int] = {}
        self.channel_ids: dict[object, int] = {}
        self.add_message = self._mcap.add_message  # (channel id, log time, data, publish time, sequence)
        self.mcap = self._mcap  # its `chunk` and `finish_chunk` are the recorder's
        self.opened_at = time.monotonic()

    @property
    def messages(self) -> int:
        """Messages in the file so far, the open chunk's included."""
        return self._mcap.message_count + self._mcap.chunk.count

    def channel(self, key, spec: ChannelSpec) -> int:
        cid = self.channel_ids.get(key)
        if cid is None:
            sid = self._schemas.get((spec.schema_name, spec.schema_data))
            if sid is None:
                sid = self._mcap.register_schema(spec.schema_name, spec.schema_encoding, spec.schema_data)
                self._schemas[(spec.schema_name, spec.schema_data)] = sid
            cid = self._mcap.register_channel(spec.topic, spec.message_encoding, sid, dict(spec.metadata))
            self.channel_ids[key] = cid
        return cid

    def size(self) -> int:
        """Bytes written to the file so far (finished chunks; not the open one)."""
        return self._mcap.position

    def flush(self, durable: bool) -> None:
        """Finish the chunk in progress and hand it to the OS (and the disk if `durable`)."""
        self._mcap.flush()
        if durable:
            os.fsync(self._stream.fileno())

    def close(self) -> None:
        self._mcap.finish()
        self._stream.flush()
        os.fsync(self._stream.fileno())
        self._stream.close()
