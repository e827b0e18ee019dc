"""What sensors see besides actors: buildings behind the sidewalks, and the paint on the ground."""
import numpy as np
import pytest

from drivebench.sensors.ground_paint import ASPHALT, WHITE, YELLOW, town_paint
from drivebench.world.geometry import boxes_overlap, to_local
from drivebench.world.town_model import SIDEWALK_WIDTH
from drivebench.world.towns import TOWN_NAMES, load_town


@pytest.mark.parametrize("name", TOWN_NAMES)
def test_buildings_stand_clear_of_every_lane_and_every_other_object(name):
    town = load_town(name)
    idx = [k for k, o in enumerate(town.objects) if o.kind == "building"]
    assert len(idx) > 20
    t = town.table
    for k in idx:
        o = town.objects[k]
        local = to_local(t.xy, np.array(o.center), o.heading)
        gap = np.hypot(np.maximum(np.abs(local[:, 0]) - o.length / 2, 0), np.maximum(np.abs(local[:, 1]) - o.width / 2, 0))
        assert (gap >= t.width[t.owner] / 2 + SIDEWALK_WIDTH).all()
        others = np.array([j for j in range(len(town.objects)) if j != k])
        assert not boxes_overlap(town.object_boxes[k], town.object_boxes[others]).any()
        assert 5.0 <= o.height <= 31.0


def paint_at(paint, xy):
    x, y = xy
    return paint.image[int((paint.y1 - y) * paint.scale), int((x - paint.x0) * paint.scale)]


def test_two_way_centre_is_double_yellow_and_same_way_dividers_are_dashed_white():
    town = load_town("Town03")
    paint = town_paint("Town03")
    roads = {l.road for l in town.lanes if l.kind == "road"}
    two_way = next(l for l in town.lanes if l.kind == "road" and l.left is None and l.length > 60
                   and (l.road[1], l.road[0]) in roads)
    s = two_way.length / 2
    h = two_way.geom.heading_at(s)
    normal = np.array([-np.sin(h), np.cos(h)])
    centre = two_way.geom.position(s, 0.0) + normal * (two_way.width / 2 - 0.15)
    assert YELLOW in [paint_at(paint, centre + normal * d) for d in (-0.1, 0.0, 0.1)]
    assert paint_at(paint, two_way.geom.position(s, 0.0)) == ASPHALT
    divided = next(l for l in town.lanes if l.kind == "road" and l.left is not None and l.length > 60)
    seen = []
    for s in np.arange(5.0, divided.length - 5.0, 0.5):
        h = divided.geom.heading_at(s)
        edge = divided.geom.position(s, 0.0) + np.array([-np.sin(h), np.cos(h)]) * divided.width / 2
        seen.append(paint_at(paint, edge) == WHITE)
    seen = np.array(seen)
    assert 0.2 < seen.mean() < 0.5       # 3 m painted in every 9 m


def test_crosswalks_are_zebra_stripes():
    town = load_town("Town01")
    paint = town_paint("Town01")
    cw = town.crosswalks[0]
    c = np.asarray(cw.corners)
    mid_along = (c[0] + c[3]) / 2, (c[1] + c[2]) / 2          # across the road, in the crosswalk's middle
    line = [paint_at(paint, mid_along[0] + (mid_along[1] - mid_along[0]) * f) for f in np.linspace(0.02, 0.98, 200)]
    changes = np.count_nonzero(np.diff(np.array(line) == WHITE))
    assert changes >= 8                                        # several stripes with asphalt between
