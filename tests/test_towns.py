"""Every town: connected lane geometry, reachability, sane layout, determinism."""
import numpy as np
import pytest

from drivebench.world.geometry import box_corners, boxes_overlap
from drivebench.world.town_builder import build_town
from drivebench.world.towns import TOWN_NAMES, TOWN_SPECS, load_town
from drivebench.world.world import BoxGrid


@pytest.mark.parametrize("name", TOWN_NAMES)
def test_successor_lanes_meet_without_gaps(name):
    town = load_town(name)
    for lane in town.lanes:
        end = lane.geom.position(lane.length, 0.0)
        for nxt in lane.successors:
            start = town.lanes[nxt].geom.position(0.0, 0.0)
            assert np.linalg.norm(end - start) < 0.05, (lane.index, town.lanes[nxt].index)
            dh = np.angle(np.exp(1j * (lane.geom.heading_at(lane.length) - town.lanes[nxt].geom.heading_at(0.0))))
            assert abs(dh) < np.radians(12), (lane.index, town.lanes[nxt].index)


@pytest.mark.parametrize("name", TOWN_NAMES)
def test_every_lane_reaches_every_other(name):
    town = load_town(name)
    def reach(start, forward=True):
        seen, stack = {start}, [start]
        while stack:
            lane = town.lanes[stack.pop()]
            nxt = lane.successors if forward else lane.predecessors
            for n in list(nxt) + [x for x in (lane.left, lane.right) if x is not None]:
                if n not in seen:
                    seen.add(n); stack.append(n)
        return seen
    assert len(reach(0)) == len(town.lanes)
    assert len(reach(0, forward=False)) == len(town.lanes)


@pytest.mark.parametrize("name", TOWN_NAMES)
def test_no_lane_runs_into_layout(name):
    """A car-sized box anywhere on any lane touches no sidewalk, barrier or object."""
    town = load_town(name)
    t, grid = town.table, BoxGrid(town.object_boxes)
    for k in range(0, len(t.xy), 2):
        cand = grid.near(t.xy[k], 4.0)
        if len(cand):
            box = box_corners(t.xy[k], t.heading[k], 4.9, 2.1)[0]
            assert not boxes_overlap(box, town.object_boxes[cand]).any(), town.lanes[t.owner[k]].index


def test_town_character():
    t = {name: load_town(name) for name in TOWN_NAMES}
    assert all(l.slot == 0 for name in ("Town01", "Town02") for l in t[name].lanes if l.kind == "road")
    assert any(j.control == "roundabout" for j in t["Town03"].junctions.values())
    assert max(l.slot for l in t["Town03"].lanes if l.kind == "road") >= 1
    assert sum(j.control == "interchange" for j in t["Town04"].junctions.values()) >= 4
    assert any(j.control == "signal" for j in t["Town05"].junctions.values())
    assert any(o.kind == "barrier" for o in t["Town05"].objects)
    assert sum(j.control in ("signal", "stop") for j in t["Town06"].junctions.values()) <= 3
    for name in ("Town01", "Town02"):
        signal = sum(j.control == "signal" for j in t[name].junctions.values())
        assert signal > sum(j.control == "stop" for j in t[name].junctions.values()) > 0
    for name in TOWN_NAMES:
        kinds = {o.kind for o in t[name].objects}
        assert kinds & {"pole", "barrier", "parked_vehicle"}


def test_build_is_deterministic():
    a, b = build_town(TOWN_SPECS["Town03"]()), build_town(TOWN_SPECS["Town03"]())
    assert np.array_equal(a.table.xy, b.table.xy)
    assert np.array_equal(a.object_boxes, b.object_boxes)


def test_unknown_town_is_named():
    with pytest.raises(KeyError, match="Town07"):
        load_town("Town07")


def _with_road(spec, k, **change):
    from dataclasses import replace
    roads = list(spec.roads)
    roads[k] = replace(roads[k], **change)
    return replace(spec, roads=tuple(roads))


@pytest.mark.parametrize("change, message", [
    ({"b": "zz"}, r"town Town01: road 0 \(A00-zz\): field 'b' names unknown node 'zz'; known nodes: A00"),
    ({"kind": "highwy"}, r"town Town01: road 0 \(A00-.*\): field 'kind' is 'highwy'; expected one of \('urban'"),
    ({"lanes_ab": 0}, r"town Town01: road 0 \(.*\): field 'lanes_ab' is 0; every road needs at least 1 lane"),
])
def test_bad_town_specs_name_the_town_road_and_field(change, message):
    from drivebench.world.town_builder import TownSpecError
    spec = _with_road(TOWN_SPECS["Town01"](), 0, **change)
    with pytest.raises(TownSpecError, match=message):
        build_town(spec)


def test_a_bad_node_control_is_named():
    from dataclasses import replace

    from drivebench.world.town_builder import TownSpecError
    spec = TOWN_SPECS["Town01"]()
    spec = replace(spec, nodes=(replace(spec.nodes[0], control="signall"),) + spec.nodes[1:])
    with pytest.raises(TownSpecError, match=r"node A00: field 'control' is 'signall'; expected one of"):
        build_town(spec)


@pytest.mark.parametrize("name", [n for n in TOWN_NAMES if load_town(n).lights])
def test_every_light_has_a_near_head_and_one_across_the_junction_over_its_lanes(name):
    town = load_town(name)
    for light in town.lights:
        near, far = light.heads
        lane = town.lanes[light.lanes[0]]
        end, heading = lane.geom.position(lane.length, 0.0), lane.geom.heading_at(lane.length)
        towards_traffic = np.array([-np.cos(heading), -np.sin(heading)])
        for head in (near, far):   # the lamps face the lane the light governs
            assert np.dot([np.cos(head.facing), np.sin(head.facing)], towards_traffic) > 0.99
        assert near.position == light.position and near.mount is None
        ahead = np.array(far.position) - end  # across the junction, over the governed lanes
        along, beside = ahead @ -towards_traffic, abs(ahead @ [-towards_traffic[1], towards_traffic[0]])
        assert along > 10.0 and beside < len(light.lanes) * 3.5, (light.id, along, beside)
        assert any(o.kind == "light_pole" and np.allclose(o.center, far.mount) for o in town.objects)
