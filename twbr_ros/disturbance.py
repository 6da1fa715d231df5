"""Disturbance force profiles (thesis section 4.3 and chapter 6; no rclpy): force [N] as a
function of time [s]."""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Protocol

import numpy as np


class Profile(Protocol):
    def force(self, t: float) -> float: ...


@dataclass(frozen=True)
class Impulse:
    """Rectangular pulses every ``period`` s from ``start``, each ``width`` x period long; the k-th
    has magnitude min(first + k increment, cap), alternating in sign when ``alternate``."""

    period: float = 1.0
    width: float = 0.05
    first: float = 25.0
    increment: float = 25.0
    alternate: bool = True
    cap: float = 225.0
    start: float = 1.0

    def index(self, t: float) -> int | None:
        """Which pulse is active at t (None between pulses)."""
        if t < self.start - 1e-12:
            return None
        k = int(math.floor((t - self.start) / self.period + 1e-9))
        phase = t - self.start - k * self.period
        return k if phase < self.width * self.period - 1e-9 else None

    def magnitude(self, k: int) -> float:
        return min(self.first + k * self.increment, self.cap)

    def force(self, t: float) -> float:
        k = self.index(t)
        if k is None:
            return 0.0
        sign = -1.0 if (self.alternate and k % 2) else 1.0
        return sign * self.magnitude(k)


@dataclass(frozen=True)
class Step:
    magnitude: float = 5.0
    start: float = 1.0

    def force(self, t: float) -> float:
        return self.magnitude if t >= self.start - 1e-12 else 0.0


@dataclass(frozen=True)
class Ramp:
    """slope x (t - start) from ``start``, held at ``cap``."""

    slope: float = 2.0
    start: float = 0.0
    cap: float = 20.0

    def force(self, t: float) -> float:
        if t < self.start:
            return 0.0
        return math.copysign(min(abs(self.slope) * (t - self.start), abs(self.cap)), self.slope)


@dataclass(frozen=True)
class Sine:
    amplitude: float = 5.0
    frequency: float = 0.5
    phase: float = 0.0
    offset: float = 0.0
    start: float = 0.0

    def force(self, t: float) -> float:
        if t < self.start:
            return 0.0
        return self.offset + self.amplitude * math.sin(2 * math.pi * self.frequency * (t - self.start) + self.phase)


class CsvProfile:
    """Force from a CSV file of ``time, force`` rows (a header line is allowed), linearly
    interpolated, zero outside the file's time range."""

    def __init__(self, path: str | Path) -> None:
        rows = []
        with open(path, newline="") as f:
            for row in csv.reader(f):
                if not row or row[0].strip().startswith("#"):
                    continue
                try:
                    rows.append((float(row[0]), float(row[1])))
                except (ValueError, IndexError):
                    if rows:
                        raise ValueError(f"{path}: bad row {row!r}") from None
        if len(rows) < 1:
            raise ValueError(f"{path}: no (time, force) rows")
        a = np.array(sorted(rows))
        if not np.all(np.isfinite(a)):
            raise ValueError(f"{path}: non-finite values")
        self.t, self.f = a[:, 0], a[:, 1]

    def force(self, t: float) -> float:
        if t < self.t[0] or t > self.t[-1]:
            return 0.0
        return float(np.interp(t, self.t, self.f))


PROFILES = ("none", "impulse", "step", "ramp", "sine", "csv")
