"""Traffic-light phase cycles: split phasing, one green approach at a time.

A junction with k signalised approaches runs k phases; phase p gives approach p
GREEN, then YELLOW, then an all-red gap before the next approach. Conflicting
movements therefore never have green together. States are a pure function of
the simulation time, so scoring, sensors and NPCs always agree.
"""
from __future__ import annotations

import zlib
from dataclasses import dataclass
from enum import IntEnum

GREEN, YELLOW, RED = "green", "yellow", "red"


class LightCode(IntEnum):
    """A light's state as a number, in the privileged observation's `lights` array."""
    NONE = 0    # no light with this id
    GREEN = 1
    YELLOW = 2
    RED = 3


LIGHT_CODES = {GREEN: LightCode.GREEN, YELLOW: LightCode.YELLOW, RED: LightCode.RED}


@dataclass(frozen=True)
class SignalTiming:
    green: float = 10.0    # [s]
    yellow: float = 3.0    # [s]
    all_red: float = 2.0   # [s]

    @property
    def slot(self) -> float:
        return self.green + self.yellow + self.all_red


def junction_offset(junction: str, cycle: float) -> float:
    """A fixed per-junction phase offset [s] (stable across processes, unlike hash())."""
    return (zlib.crc32(junction.encode()) % 1000) / 1000.0 * cycle


def light_state(t: float, phase: int, phases: int, junction: str, timing: SignalTiming = SignalTiming()) -> str:
    """State of the light green in `phase` of a junction with `phases` phases at time t [s]."""
    cycle = phases * timing.slot
    local = (t + junction_offset(junction, cycle)) % cycle
    active, within = int(local // timing.slot), local % timing.slot
    if active != phase:
        return RED
    if within < timing.green:
        return GREEN
    if within < timing.green + timing.yellow:
        return YELLOW
    return RED
