"""rosbag2-layout MCAP bags (no rclpy): writing, reading, crash recovery and run analysis.

A bag is a directory with ``metadata.yaml`` (rosbag2 version 9) and one or more ``.mcap`` files
(profile ``ros2``, schema encoding ``ros2msg`` with each type's full dependency text, message
encoding ``cdr``, ``offered_qos_profiles`` in the channel metadata, zstd-compressed chunks).
Files are written unbuffered, so every complete chunk is on disk even if the writer is killed;
:func:`recover` rebuilds a readable bag from such files.
"""

from __future__ import annotations

import os
import struct
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Iterator, NamedTuple

import yaml

class _NoAliases(yaml.SafeDumper):
    def ignore_aliases(self, data: Any) -> bool:
        return True


def _dump(data: Any) -> str:
    return yaml.dump(data, Dumper=_NoAliases, sort_keys=False)


#: Chunk size [bytes] before a chunk is compressed and written; what SIGKILL can lose at most.
DEFAULT_CHUNK_SIZE = 256 * 1024


class BagError(RuntimeError):
    """A bag is missing, truncated or not a twbr/rosbag2 MCAP bag; ``str()`` is one line."""


def _typestore(distro: str | None = None) -> Any:
    from rosbags.typesys import Stores, get_typestore

    distro = (distro or os.environ.get("ROS_DISTRO") or "jazzy").lower()
    store = {"kilted": Stores.ROS2_KILTED}.get(distro, Stores.ROS2_JAZZY)
    return get_typestore(store)


_TS: Any = None


def typestore() -> Any:
    global _TS
    if _TS is None:
        _TS = _typestore()
    return _TS


def message_definition(msgtype: str) -> str:
    """Full ``ros2msg`` text of a type with its dependencies (as rosbag2 stores it)."""
    try:
        return typestore().generate_msgdef(msgtype, ros_version=2)[0]
    except Exception as err:  # noqa: BLE001 - rosbags raises several kinds for unknown types
        raise BagError(f"no message definition for {msgtype}: {err}") from err


def qos_dict(reliability: str, durability: str, history: str = "keep_last", depth: int = 10) -> dict[str, Any]:
    """One offered QoS profile in rosbag2 v9 metadata form."""
    inf = {"sec": 2147483647, "nsec": 4294967295}
    return {
        "history": history, "depth": depth, "reliability": reliability, "durability": durability,
        "deadline": inf, "lifespan": inf, "liveliness": "automatic", "liveliness_lease_duration": inf,
        "avoid_ros_namespace_conventions": False,
    }


class _WriteThrough:
    """A file that hands every write to the OS at once, in full (raw writes may be partial), so
    a chunk the MCAP writer has emitted survives the writer being killed."""

    def __init__(self, path: Path) -> None:
        self._fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
        self._pos = 0
        self.closed = False

    def write(self, data: bytes) -> int:
        view = memoryview(data)
        while view:
            n = os.write(self._fd, view)
            view = view[n:]
        self._pos += len(data)
        return len(data)

    def tell(self) -> int:
        return self._pos

    def flush(self) -> None:
        pass

    def close(self) -> None:
        if not self.closed:
            os.close(self._fd)
            self.closed = True


@dataclass
class _Topic:
    name: str
    msgtype: str
    qos: list[dict[str, Any]]
    channel: dict[int, int] = field(default_factory=dict)  # file index -> channel id
    count: int = 0


@dataclass
class _File:
    path: Path
    stream: Any
    writer: Any
    start: int | None = None
    end: int | None = None
    count: int = 0
    size: int = 0


class BagWriter:
    """Writes serialized CDR messages into a rosbag2 MCAP bag directory.

    Parameters
    ----------
    path : bag directory (created; must not exist or be empty)
    compression : ``zstd`` or ``none`` (chunk compression)
    chunk_size : uncompressed bytes per chunk
    split_size : start a new file after this many bytes (0 = never)
    split_duration : start a new file after this many nanoseconds of log time (0 = never)
    """

    def __init__(self, path: str | Path, compression: str = "zstd", chunk_size: int = DEFAULT_CHUNK_SIZE, split_size: int = 0, split_duration: int = 0) -> None:
        from mcap.writer import CompressionType

        self.path = Path(path)
        if self.path.exists() and any(self.path.iterdir()):
            raise BagError(f"{self.path} exists and is not empty")
        self.path.mkdir(parents=True, exist_ok=True)
        comp = {"zstd": CompressionType.ZSTD, "none": CompressionType.NONE, "lz4": CompressionType.LZ4}
        if compression not in comp:
            raise BagError(f"compression must be one of {', '.join(comp)}")
        self._compression = comp[compression]
        self.chunk_size = chunk_size
        self.split_size = split_size
        self.split_duration = split_duration
        self.topics: dict[str, _Topic] = {}
        self.files: list[_File] = []
        self.custom_data: dict[str, str] = {}
        self._schemas: dict[tuple[int, str], int] = {}
        self._open_file()

    def _open_file(self) -> None:
        from mcap.writer import Writer

        p = self.path / f"{self.path.name}_{len(self.files)}.mcap"
        stream = _WriteThrough(p)
        w = Writer(stream, chunk_size=self.chunk_size, compression=self._compression)
        w.start(profile="ros2", library="twbr_ros")
        self.files.append(_File(p, stream, w))
        for t in self.topics.values():
            self._register(t)

    def _register(self, t: _Topic) -> int:
        idx = len(self.files) - 1
        f = self.files[idx]
        key = (idx, t.msgtype)
        if key not in self._schemas:
            self._schemas[key] = f.writer.register_schema(name=t.msgtype, encoding="ros2msg", data=message_definition(t.msgtype).encode())
        cid = f.writer.register_channel(
            topic=t.name, message_encoding="cdr", schema_id=self._schemas[key],
            metadata={"offered_qos_profiles": _dump(t.qos), "topic_type_hash": ""},
        )
        t.channel[idx] = cid
        return cid

    def add_topic(self, name: str, msgtype: str, qos: list[dict[str, Any]] | None = None) -> None:
        if name in self.topics:
            return
        t = _Topic(name, msgtype, qos or [qos_dict("reliable", "volatile")])
        self.topics[name] = t
        self._register(t)

    def write(self, topic: str, log_time: int, data: bytes, publish_time: int | None = None) -> None:
        """Write one serialized message; ``log_time`` [ns]."""
        f = self.files[-1]
        if f.count and (
            (self.split_size and f.size >= self.split_size)
            or (self.split_duration and f.start is not None and log_time - f.start >= self.split_duration)
        ):
            self._close_file(f)
            self._open_file()
            f = self.files[-1]
        t = self.topics[topic]
        idx = len(self.files) - 1
        f.writer.add_message(channel_id=t.channel[idx], log_time=log_time, data=data, publish_time=publish_time if publish_time is not None else log_time, sequence=t.count)
        t.count += 1
        f.count += 1
        f.size += len(data)
        f.start = log_time if f.start is None else min(f.start, log_time)
        f.end = log_time if f.end is None else max(f.end, log_time)

    @staticmethod
    def _close_file(f: _File) -> None:
        f.writer.finish()
        f.stream.close()

    def close(self) -> Path:
        """Finish the open file (summary, index) and write ``metadata.yaml``."""
        if self.files and not self.files[-1].stream.closed:
            self._close_file(self.files[-1])
        write_metadata(self.path, self.files_info(), {n: (t.msgtype, t.qos, t.count) for n, t in self.topics.items()}, self.custom_data)
        return self.path

    def files_info(self) -> list[tuple[str, int, int, int]]:
        return [(f.path.name, f.start or 0, (f.end or 0) - (f.start or 0), f.count) for f in self.files]


def write_metadata(path: Path, files: list[tuple[str, int, int, int]], topics: dict[str, tuple[str, list, int]], custom_data: dict[str, str] | None = None) -> Path:
    """Write a rosbag2 version 9 ``metadata.yaml``."""
    starts = [s for _, s, _, n in files if n]
    ends = [s + d for _, s, d, n in files if n]
    start = min(starts) if starts else 0
    info = {
        "version": 9,
        "storage_identifier": "mcap",
        "duration": {"nanoseconds": (max(ends) - start) if ends else 0},
        "starting_time": {"nanoseconds_since_epoch": start},
        "message_count": sum(n for *_, n in files),
        "topics_with_message_count": [
            {
                "topic_metadata": {"name": name, "type": typ, "serialization_format": "cdr", "offered_qos_profiles": qos, "type_description_hash": ""},
                "message_count": count,
            }
            for name, (typ, qos, count) in sorted(topics.items())
        ],
        "compression_format": "",
        "compression_mode": "",
        "relative_file_paths": [name for name, *_ in files],
        "files": [{"path": name, "starting_time": {"nanoseconds_since_epoch": s}, "duration": {"nanoseconds": d}, "message_count": n} for name, s, d, n in files],
        "custom_data": dict(custom_data or {}),
        "ros_distro": os.environ.get("ROS_DISTRO", "jazzy"),
    }
    out = Path(path) / "metadata.yaml"
    out.write_text(_dump({"rosbag2_bagfile_information": info}))
    return out


# ---------------------------------------------------------------------------------------- reading


class RawMessage(NamedTuple):
    topic: str
    msgtype: str
    log_time: int
    data: bytes


def _mcap_files(path: Path) -> list[Path]:
    if path.is_file() and path.suffix == ".mcap":
        return [path]
    if not path.is_dir():
        raise BagError(f"{path}: no such bag (a directory with metadata.yaml and .mcap files)")
    meta = path / "metadata.yaml"
    if meta.exists():
        try:
            info = yaml.safe_load(meta.read_text())["rosbag2_bagfile_information"]
            files = [path / f for f in info["relative_file_paths"]]
        except Exception as err:  # noqa: BLE001
            raise BagError(f"{meta}: not a rosbag2 metadata file ({err})") from err
        missing = [f.name for f in files if not f.exists()]
        if missing:
            raise BagError(f"{path}: files listed in metadata.yaml are missing: {missing}")
        return files
    files = sorted(path.glob("*.mcap"))
    if not files:
        raise BagError(f"{path}: no metadata.yaml and no .mcap files")
    return files


def read_messages(path: str | Path, topics: set[str] | None = None, allow_truncated: bool = False) -> Iterator[RawMessage]:
    """Every message of a bag, file by file in log-time order within each file."""
    from mcap.exceptions import McapError
    from mcap.reader import make_reader

    for f in _mcap_files(Path(path)):
        with open(f, "rb") as stream:
            try:
                reader = make_reader(stream)
                for schema, channel, msg in reader.iter_messages(topics=list(topics) if topics else None, log_time_order=not allow_truncated):
                    yield RawMessage(channel.topic, schema.name if schema else "", msg.log_time, msg.data)
            except (McapError, EOFError, ValueError, KeyError, struct.error) as err:
                if allow_truncated:
                    return
                raise BagError(f"{f}: unreadable or truncated MCAP ({type(err).__name__}: {err}); try: twbr bag recover {Path(path)}") from err


def recover(path: str | Path) -> tuple[Path, int]:
    """Rebuild every readable message of a bag whose writer died (no summary, no metadata).

    Reads each ``.mcap`` as a stream up to its last complete chunk, writes a clean file beside it
    (the damaged one is kept as ``*.mcap.damaged``) and a fresh ``metadata.yaml``. Returns the bag
    directory and the number of messages recovered.
    """
    from mcap.exceptions import McapError
    from mcap.records import Channel, Message, Schema
    from mcap.stream_reader import StreamReader
    from mcap.writer import Writer

    path = Path(path)
    if not path.is_dir():
        raise BagError(f"{path}: no such bag directory")
    files = sorted(p for p in path.glob("*.mcap"))
    if not files:
        raise BagError(f"{path}: no .mcap files to recover")
    topics: dict[str, tuple[str, list, int]] = {}
    infos = []
    total = 0
    for f in files:
        damaged = f.with_suffix(".mcap.damaged")
        f.rename(damaged)
        schemas: dict[int, Schema] = {}
        channels: dict[int, Channel] = {}
        out_ids: dict[int, int] = {}
        out_schema: dict[int, int] = {}
        start = end = None
        count = 0
        with open(damaged, "rb") as src, open(f, "wb") as dst:
            w = Writer(dst)
            w.start(profile="ros2", library="twbr_ros recover")
            try:
                for rec in StreamReader(src, skip_magic=False, emit_chunks=False, validate_crcs=True).records:
                    if isinstance(rec, Schema):
                        schemas[rec.id] = rec
                    elif isinstance(rec, Channel):
                        channels[rec.id] = rec
                    elif isinstance(rec, Message):
                        ch = channels.get(rec.channel_id)
                        if ch is None:
                            continue
                        if ch.id not in out_ids:
                            sc = schemas.get(ch.schema_id)
                            if sc is not None and sc.id not in out_schema:
                                out_schema[sc.id] = w.register_schema(sc.name, sc.encoding, sc.data)
                            out_ids[ch.id] = w.register_channel(ch.topic, ch.message_encoding, out_schema.get(ch.schema_id, 0), ch.metadata)
                        w.add_message(out_ids[ch.id], rec.log_time, rec.data, rec.publish_time, rec.sequence)
                        count += 1
                        start = rec.log_time if start is None else min(start, rec.log_time)
                        end = rec.log_time if end is None else max(end, rec.log_time)
                        sc = schemas.get(ch.schema_id)
                        typ = sc.name if sc else ""
                        qos = yaml.safe_load(ch.metadata.get("offered_qos_profiles", "[]") or "[]")
                        prev = topics.get(ch.topic, (typ, qos, 0))
                        topics[ch.topic] = (typ, qos, prev[2] + 1)
            except (McapError, EOFError, ValueError, OSError, struct.error):
                pass  # the tail after the last complete record is what the crash cost
            w.finish()
        infos.append((f.name, start or 0, (end or 0) - (start or 0), count))
        total += count
    write_metadata(path, infos, topics, {"recovered": "true"})
    return path, total


def bag_counts(path: str | Path) -> dict[str, int]:
    """Messages per topic as ``metadata.yaml`` states them."""
    meta = Path(path) / "metadata.yaml"
    if not meta.exists():
        raise BagError(f"{path}: no metadata.yaml")
    info = yaml.safe_load(meta.read_text())["rosbag2_bagfile_information"]
    return {t["topic_metadata"]["name"]: int(t["message_count"]) for t in info["topics_with_message_count"]}


def deserialize(data: bytes, msgtype: str) -> Any:
    return typestore().deserialize_cdr(data, msgtype)
