"""Privileged labels: BEV semantics where the road is, objects at their ego-frame positions."""
import numpy as np

from drivebench.sensors.bev import BevSpec, cell_of
from drivebench.sensors.labels import LANE_MARKING, OTHER, ROAD, bev_semantics, object_list
from tests.conftest import ego_on_road


def test_bev_semantics_road_under_the_ego_and_markings_beside_it():
    world, lane = ego_on_road()
    lab = bev_semantics(world)
    spec = BevSpec()
    r, c = cell_of(spec, np.array([[5.0, 0.0], [5.0, lane.width / 2], [5.0, -(lane.width / 2 + 6.0)]]))
    assert lab.shape == spec.size
    assert lab[r[0], c[0]] == ROAD                            # our lane ahead
    assert LANE_MARKING in lab[r[1], c[1] - 1:c[1] + 2]        # its left edge line
    assert lab[r[2], c[2]] == OTHER                            # beyond the kerb


def test_object_list_in_the_ego_frame():
    world, lane = ego_on_road()
    npc = world.traffic.new_npc(lane.uid, 30.0, 4.0)
    world.traffic.npcs.append(npc)
    objs = object_list(world)
    assert objs.shape == (1, 9)
    cls, x, y, length, width, height, yaw, speed, _ = objs[0]
    assert cls == 1 and abs(x - 20.0) < 0.05 and abs(y) < 0.05 and abs(yaw) < 1e-3
    assert (length, width, speed) == (np.float32(npc.length), np.float32(npc.width), np.float32(4.0))
