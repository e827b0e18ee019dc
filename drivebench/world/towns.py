"""The six towns, each with its CARLA namesake's character, built from the road kit."""
from __future__ import annotations

from functools import lru_cache

from drivebench.world.town_builder import build_town
from drivebench.world.town_model import NodeSpec, RoadSpec, Town, TownSpec

TOWN_NAMES = ("Town01", "Town02", "Town03", "Town04", "Town05", "Town06")


def _grid(prefix: str, xs: list[float], ys: list[float], *, lanes=lambda a, b: 1,
          remove: frozenset = frozenset(), stops: frozenset = frozenset(),
          special: dict | None = None, y0: float = 0.0) -> tuple[list[NodeSpec], list[RoadSpec]]:
    """Grid nodes and roads. `remove` holds ((i, j), (i2, j2)) edges to leave out;
    degree-2 nodes become curves, others signals unless in `stops` or `special`."""
    name = lambda i, j: f"{prefix}{i}{j}"
    edges = []
    for i in range(len(xs)):
        for j in range(len(ys)):
            for di, dj in ((1, 0), (0, 1)):
                a, b = (i, j), (i + di, j + dj)
                if b[0] < len(xs) and b[1] < len(ys) and (a, b) not in remove:
                    edges.append((a, b))
    degree: dict = {}
    for a, b in edges:
        degree[a] = degree.get(a, 0) + 1
        degree[b] = degree.get(b, 0) + 1
    special = special or {}
    nodes = []
    for (i, j), d in sorted(degree.items()):
        control = special.get((i, j), "curve" if d == 2 else ("stop" if (i, j) in stops else "signal"))
        nodes.append(NodeSpec(name(i, j), xs[i], ys[j] + y0, control))
    roads = [RoadSpec(name(*a), name(*b), lanes(a, b), lanes(a, b)) for a, b in edges]
    return nodes, roads


def _town01() -> TownSpec:
    nodes, roads = _grid("A", [0, 110, 220, 330], [0, 100, 200],
                         remove=frozenset({((1, 1), (1, 2)), ((2, 0), (2, 1))}),
                         stops=frozenset({(3, 1)}))
    return TownSpec("Town01", "Small town, one lane each way, T- and X-junctions, mostly signalised.",
                    tuple(nodes), tuple(roads), npc_spacing=35.0, pedestrians=40, seed=1)


def _town02() -> TownSpec:
    nodes, roads = _grid("B", [0, 80, 160, 240], [0, 75, 150],
                         remove=frozenset({((1, 0), (1, 1)), ((2, 1), (2, 2))}),
                         stops=frozenset({(0, 1)}))
    return TownSpec("Town02", "Smaller town, one lane each way, T-junctions, mostly signalised.",
                    tuple(nodes), tuple(roads), npc_spacing=35.0, pedestrians=40, seed=2)


def _town03() -> TownSpec:
    major = lambda a, b: 2 if (a[0] == b[0] == 1) or (a[1] == b[1] == 1) else 1
    nodes, roads = _grid("C", [0, 120, 240, 360, 480], [0, 110, 220, 330], lanes=major,
                         remove=frozenset({((4, 1), (4, 2))}), stops=frozenset({(0, 2), (2, 3)}),
                         special={(3, 2): "roundabout"})
    return TownSpec("Town03", "Larger urban map: multi-lane avenues, a roundabout, signalised junctions.",
                    tuple(nodes), tuple(roads), npc_spacing=28.0, pedestrians=50, seed=3,
                    building_height=(8.0, 30.0))


def _town04() -> TownSpec:
    hw = [NodeSpec("H0", 0, 0, "curve"), NodeSpec("H1", 450, 0, "interchange"),
          NodeSpec("H2", 900, 0, "curve"), NodeSpec("H3", 900, 300, "interchange"),
          NodeSpec("H4", 900, 600, "curve"), NodeSpec("H5", 450, 600, "interchange"),
          NodeSpec("H6", 0, 600, "curve"), NodeSpec("H7", 0, 300, "interchange")]
    roads = [RoadSpec(hw[k].name, hw[(k + 1) % 8].name, 3, 3, "highway") for k in range(8)]
    town_nodes, town_roads = _grid("D", [300, 450, 600], [200, 300, 400])
    nodes = hw + town_nodes
    roads += town_roads + [RoadSpec("H1", "D10", 1, 1, "ramp"), RoadSpec("H3", "D21", 1, 1, "ramp"),
                           RoadSpec("H5", "D12", 1, 1, "ramp"), RoadSpec("H7", "D01", 1, 1, "ramp")]
    return TownSpec("Town04", "Three-lane highway loop with on- and off-ramps around a small town.",
                    tuple(nodes), tuple(roads), npc_spacing=30.0, pedestrians=25, seed=4)


def _town05() -> TownSpec:
    xs = [0, 150, 300, 450, 600]
    south_n, south_r = _grid("S", xs, [0, 110], lanes=lambda a, b: 2)
    north_n, north_r = _grid("N", xs, [0, 110], lanes=lambda a, b: 2, y0=330)
    mids = [NodeSpec(f"M{i}", x, 220, "interchange") for i, x in enumerate(xs)]
    loop = [NodeSpec("MW", -150, 220, "curve"), NodeSpec("TW", -150, 600, "curve"),
            NodeSpec("TE", 750, 600, "curve"), NodeSpec("ME", 750, 220, "curve")]
    chain = ["MW"] + [m.name for m in mids] + ["ME", "TE", "TW"]
    roads = [RoadSpec(chain[k], chain[(k + 1) % len(chain)], 3, 3, "highway") for k in range(len(chain))]
    for i in range(len(xs)):
        roads += [RoadSpec(f"S{i}1", f"M{i}", 2, 2), RoadSpec(f"M{i}", f"N{i}0", 2, 2)]
    south_n = [NodeSpec(n.name, n.x, n.y, "signal" if n.y == 110 else n.control) for n in south_n]
    north_n = [NodeSpec(n.name, n.x, n.y, "signal" if n.y == 330 else n.control) for n in north_n]
    return TownSpec("Town05", "Grid of two-lane urban roads with a three-lane highway through it.",
                    tuple(south_n + north_n + mids + loop), tuple(south_r + north_r + roads),
                    npc_spacing=28.0, pedestrians=40, seed=5, building_height=(8.0, 30.0))


def _town06() -> TownSpec:
    nodes = [NodeSpec("W0", 0, 0, "curve"), NodeSpec("E0", 1600, 0, "curve"),
             NodeSpec("E1", 1600, 400, "curve"), NodeSpec("W1", 0, 400, "curve")]
    south = ["W0", "X0", "X1", "X2", "E0"]
    north = ["W1", "Y0", "Y1", "Y2", "E1"]
    for k, x in enumerate((400, 800, 1200)):
        nodes += [NodeSpec(f"X{k}", x, 0, "interchange"), NodeSpec(f"Y{k}", x, 400, "interchange"),
                  NodeSpec(f"L{k}", x, 200, "signal")]
    roads = [RoadSpec(a, b, 3, 3, "highway") for a, b in zip(south[:-1], south[1:])]
    roads += [RoadSpec(a, b, 3, 3, "highway") for a, b in zip(north[:-1], north[1:])]
    roads += [RoadSpec("E0", "E1", 3, 3, "highway"), RoadSpec("W1", "W0", 3, 3, "highway")]
    for k in range(3):
        roads += [RoadSpec(f"X{k}", f"L{k}", 1, 1, "ramp"), RoadSpec(f"L{k}", f"Y{k}", 1, 1, "ramp")]
    roads += [RoadSpec("L0", "L1", 1, 1), RoadSpec("L1", "L2", 1, 1)]
    return TownSpec("Town06", "Long three-lane highways with many exits and few junctions.",
                    tuple(nodes), tuple(roads), npc_spacing=30.0, pedestrians=20, seed=6)


TOWN_SPECS = {"Town01": _town01, "Town02": _town02, "Town03": _town03,
              "Town04": _town04, "Town05": _town05, "Town06": _town06}


@lru_cache(maxsize=None)
def load_town(name: str) -> Town:
    """The built town (cached per process: towns are immutable once built)."""
    if name not in TOWN_SPECS:
        raise KeyError(f"unknown town {name!r}; expected one of {', '.join(TOWN_NAMES)}")
    return build_town(TOWN_SPECS[name]())
