"""The town model: what a town is made of, from its spec (junction nodes joined by roads) to the
built lanes, junctions, signals, crosswalks, sidewalks and layout objects.

`town_builder.build_town` turns a `TownSpec` into a `Town`; everything else reads a `Town`.
Right-hand traffic; lane slot 0 lies next to the centre line.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from highway_env.road.road import RoadNetwork

from drivebench.world.lanes import Lane, LaneTable

URBAN_LANE_WIDTH = 3.5     # [m]
HIGHWAY_LANE_WIDTH = 3.75  # [m]
SIDEWALK_WIDTH = 3.0       # [m]
SHOULDER_WIDTH = 3.0       # [m] highway shoulder outside the last lane
CROSSWALK_WIDTH = 3.0      # [m] along the road
SPEED_LIMITS = {"urban": 13.9, "highway": 25.0, "ramp": 16.7}  # [m/s]: 50, 90, 60 km/h
ROAD_KINDS = tuple(SPEED_LIMITS)
CONTROLS = ("signal", "stop", "interchange", "roundabout", "curve")


@dataclass(frozen=True)
class NodeSpec:
    name: str
    x: float  # [m]
    y: float  # [m]
    control: str = "signal"  # one of CONTROLS


@dataclass(frozen=True)
class RoadSpec:
    a: str
    b: str
    lanes_ab: int = 1  # lanes driving from a to b
    lanes_ba: int = 1
    kind: str = "urban"  # urban | highway | ramp


@dataclass(frozen=True)
class TownSpec:
    name: str
    description: str
    nodes: tuple[NodeSpec, ...]
    roads: tuple[RoadSpec, ...]
    npc_spacing: float = 30.0   # [m] of lane per NPC vehicle near the ego (dense)
    pedestrians: int = 40       # walkers kept near the ego
    seed: int = 0               # static-object placement
    building_height: tuple[float, float] = (6.0, 16.0)  # [m] range of the buildings along urban streets


@dataclass(frozen=True)
class StaticObject:
    """A collidable layout object: a box with a height, drawn by sensors."""
    id: int
    kind: str  # sidewalk | island | barrier | pole | parked_vehicle | light_pole | sign_post | building
    center: tuple[float, float]
    heading: float
    length: float
    width: float
    height: float


SIGNAL_HEAD_SIZE = (0.3, 0.45, 1.2)  # [m] depth (along its facing), width, height: three lamps stacked
NEAR_HEAD_BOTTOM = 3.8   # [m] the head on top of the light's own pole (5 m) at the near kerb
FAR_HEAD_BOTTOM = 5.0    # [m] the head on a mast arm across the junction


@dataclass(frozen=True)
class SignalHead:
    """One head of a traffic light. Its lamps face the lane it governs (CARLA's do): from any other
    side a camera sees the dark housing."""
    position: tuple[float, float]
    facing: float                 # [rad] the direction its lamps face: towards the traffic it governs
    bottom: float                 # [m] above the road
    mount: tuple[float, float] | None = None  # the pole a mast arm reaches over from (None: on its own pole)


@dataclass(frozen=True)
class TrafficLight:
    id: int
    junction: str
    phase: int                    # which phase of the junction's cycle is green for it
    position: tuple[float, float]  # pole, kerb side of the stop line
    stop_line: tuple[tuple[float, float], tuple[float, float]]
    lanes: tuple[int, ...]        # incoming lanes it controls
    heads: tuple[SignalHead, ...] = ()  # on its pole, and across the junction over its lanes


@dataclass(frozen=True)
class StopSign:
    id: int
    junction: str
    position: tuple[float, float]
    stop_line: tuple[tuple[float, float], tuple[float, float]]
    lanes: tuple[int, ...]
    zone_length: float = 6.0      # [m] before the stop line where the ego must stop


@dataclass(frozen=True)
class Crosswalk:
    id: int
    junction: str | None
    corners: np.ndarray           # (4, 2)
    walk: tuple[tuple[float, float], tuple[float, float]]  # sidewalk to sidewalk
    phase: int | None             # pedestrians cross when this phase is NOT green (signals)


@dataclass(frozen=True)
class Sidewalk:
    """A walkable strip along one side of an urban road; its centre line is walked."""
    id: int
    start: tuple[float, float]
    end: tuple[float, float]
    crosswalk_start: int | None   # crosswalk at each end, if any
    crosswalk_end: int | None
    opposite: int | None = None   # sidewalk on the other side of the same road


@dataclass
class Arm:
    road: RoadSpec
    angle: float                  # [rad] direction from the node along the road
    lanes_in: list[int] = field(default_factory=list)   # uids by slot
    lanes_out: list[int] = field(default_factory=list)

    @property
    def axis(self) -> np.ndarray:
        return np.array([np.cos(self.angle), np.sin(self.angle)])

    @property
    def normal(self) -> np.ndarray:  # left of the axis: incoming lanes lie on this side
        return np.array([-np.sin(self.angle), np.cos(self.angle)])


@dataclass
class Junction:
    name: str
    center: np.ndarray
    control: str
    radius: float                 # [m] of the junction box (crosswalks start here)
    stop_distance: float          # [m] from the centre to the stop lines
    arms: list[Arm]
    connectors: list[int] = field(default_factory=list)
    lights: list[int] = field(default_factory=list)
    stop_signs: list[int] = field(default_factory=list)
    phases: int = 0               # number of signal phases (one per arm: split phasing)


@dataclass
class Gate:
    """Control at the end of an incoming lane: signal, stop or yield."""
    id: int
    lane: int
    junction: str
    kind: str                     # signal | stop | yield | free
    light: int | None = None
    stop_sign: int | None = None


@dataclass
class Town:
    name: str
    spec: TownSpec
    network: RoadNetwork
    lanes: list[Lane]
    table: LaneTable
    junctions: dict[str, Junction]
    gates: list[Gate]
    lights: list[TrafficLight]
    stop_signs: list[StopSign]
    crosswalks: list[Crosswalk]
    sidewalks: list[Sidewalk]
    objects: list[StaticObject]
    object_boxes: np.ndarray      # (N, 4, 2) corners of `objects`
    bounds: tuple[float, float, float, float]  # xmin, ymin, xmax, ymax


def lane_width(kind: str) -> float:
    """[m] of one lane of a road of this kind."""
    return HIGHWAY_LANE_WIDTH if kind in ("highway", "ramp") else URBAN_LANE_WIDTH
