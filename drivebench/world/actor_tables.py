"""Column layouts of the privileged actor tables, defined once for the world that writes them,
the env that pads them into observations and the agents that read them.

`VehicleColumn.X` etc. are plain ints, so `table[:, VehicleColumn.LEVEL]` reads like the layout.
"""
from __future__ import annotations

from enum import IntEnum


class VehicleColumn(IntEnum):
    """One row per NPC vehicle, world frame."""
    ID = 0
    X = 1            # [m]
    Y = 2            # [m]
    HEADING = 3      # [rad]
    SPEED = 4        # [m/s]
    LENGTH = 5       # [m]
    WIDTH = 6        # [m]
    HEIGHT = 7       # [m]
    BRAKING = 8      # 1 while decelerating harder than 1 m/s^2 (brake lamps)
    LEVEL = 9        # deck level of its lane (flyovers: 1, 2)


class WalkerColumn(IntEnum):
    """One row per walker, world frame."""
    ID = 0
    X = 1            # [m]
    Y = 2            # [m]
    HEADING = 3      # [rad]
    SPEED = 4        # [m/s], 0 while waiting or after a hit
    CROSSING = 5     # 1 while on the road


VEHICLE_COLUMNS = tuple(c.name.lower() for c in VehicleColumn)
WALKER_COLUMNS = tuple(c.name.lower() for c in WalkerColumn)
