"""Launch-free process management: start nodes through their entry points and stop exactly them.

Every process is started in a session of its own and remembered by PID; :meth:`ProcessGroup.stop`
sends SIGINT, waits a grace period, then SIGKILLs what is left, so a run never leaves orphans and
never signals a process it did not start.
"""

from __future__ import annotations

import fcntl
import os
import random
import signal
import subprocess
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import IO, Sequence

from twbr_ros.netdefaults import apply_network_defaults

#: Domain IDs safe with the default DDS port mapping on Linux (0 is everyone's default: skip it).
DOMAIN_RANGE = range(1, 102)


class DomainLease:
    """An exclusive ``ROS_DOMAIN_ID`` on this host, held through a lock file until released."""

    def __init__(self, domain_id: int, fd: int) -> None:
        self.domain_id = domain_id
        self._fd = fd

    def release(self) -> None:
        if self._fd >= 0:
            os.close(self._fd)
            self._fd = -1

    def __enter__(self) -> "DomainLease":
        return self

    def __exit__(self, *exc: object) -> None:
        self.release()


def allocate_domain_id(seed: int | None = None) -> DomainLease:
    """Lease a ROS domain no other twbr_ros run on this host holds."""
    ids = list(DOMAIN_RANGE)
    random.Random(seed if seed is not None else os.getpid() ^ time.time_ns()).shuffle(ids)
    lock_dir = Path(tempfile.gettempdir())
    for did in ids:
        fd = os.open(lock_dir / f"twbr_ros_domain_{did}.lock", os.O_CREAT | os.O_RDWR, 0o666)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            os.close(fd)
            continue
        return DomainLease(did, fd)
    raise RuntimeError("no free ROS_DOMAIN_ID in 1..101 on this host")


def node_env(domain_id: int, base: dict[str, str] | None = None) -> dict[str, str]:
    """Environment for a node process: the given domain, localhost discovery unless set."""
    env = dict(os.environ if base is None else base)
    apply_network_defaults(env)
    env["ROS_DOMAIN_ID"] = str(domain_id)
    env.setdefault("PYTHONUNBUFFERED", "1")
    return env


@dataclass
class Managed:
    name: str
    argv: list[str]
    proc: subprocess.Popen
    log_path: Path | None = None


@dataclass
class ProcessGroup:
    """The processes one run started, by PID."""

    env: dict[str, str]
    log_dir: Path | None = None
    procs: list[Managed] = field(default_factory=list)

    def start(self, name: str, argv: Sequence[str]) -> Managed:
        log: IO[bytes] | int
        path = None
        if self.log_dir is not None:
            self.log_dir.mkdir(parents=True, exist_ok=True)
            path = self.log_dir / f"{name}.log"
            log = open(path, "wb")  # noqa: SIM115 - closed when the process is reaped
        else:
            log = subprocess.DEVNULL
        proc = subprocess.Popen(list(argv), env=self.env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
        if not isinstance(log, int):
            log.close()
        m = Managed(name, list(argv), proc, path)
        self.procs.append(m)
        return m

    def pids(self) -> list[int]:
        return [m.proc.pid for m in self.procs]

    def stop(self, grace: float = 5.0) -> dict[str, int | None]:
        """SIGINT every live process, SIGKILL those still alive after ``grace`` s; return codes."""
        for m in self.procs:
            if m.proc.poll() is None:
                try:
                    os.killpg(m.proc.pid, signal.SIGINT)
                except ProcessLookupError:
                    pass
        deadline = time.monotonic() + grace
        for m in self.procs:
            try:
                m.proc.wait(timeout=max(0.0, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                try:
                    os.killpg(m.proc.pid, signal.SIGKILL)
                except ProcessLookupError:
                    pass
                m.proc.wait()
        return {m.name: m.proc.returncode for m in self.procs}

    def __enter__(self) -> "ProcessGroup":
        return self

    def __exit__(self, *exc: object) -> None:
        self.stop()
