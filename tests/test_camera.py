"""The camera: projection geometry, depth on a box face, semantics, weather invariance, determinism."""
import numpy as np

from drivebench.routing.weather import Weather
from drivebench.sensors.camera import SKY_DEPTH, CameraSpec, pixel_rays, render
from drivebench.sensors.scene import (
    PEDESTRIAN,
    RED_LIGHT,
    ROAD,
    VEHICLE,
    SceneBoxes,
    scene_boxes,
)
from tests.conftest import ego_on_road, empty_world, place_ego, signal_lane

SPEC = CameraSpec()


def boxes(rows):
    a = np.array(rows, float).reshape(-1, 8)
    return SceneBoxes(a[:, 0:2], a[:, 2], a[:, 3], a[:, 4], a[:, 5], a[:, 6], a[:, 7].astype(int),
                      np.full((len(a), 3), 200, np.uint8))


def test_a_known_point_lands_on_the_expected_pixel():
    rays = pixel_rays(SPEC)
    f = float(rays["f"])
    # a point 20 m straight ahead of the front camera at its own height sits on the centre column/row
    assert abs(np.degrees(rays["az"][SPEC.crop // 2])) < 0.2
    # 10 m ahead, 2 m to the left, on the ground: column (cx - f * y / x), row (cy + f * z / x)
    x, y, z = 10.0, 2.0, -SPEC.mount_z
    u = SPEC.width / 2 - f * y / x
    v = SPEC.height / 2 - f * z / x
    col = int(u) + (SPEC.crop - SPEC.width) // 2  # the front camera sits in the middle of the crop
    assert abs(rays["az"][col] - np.arctan2(y, x)) < 2 * np.radians(SPEC.fov) / SPEC.width
    assert abs(rays["rise"][int(v)] - z / x) < 1.5 / f


def test_depth_on_a_box_face_equals_its_distance():
    world, lane = ego_on_road()
    e = world.ego
    ahead = e.position + 15.0 * np.array([np.cos(e.heading), np.sin(e.heading)])
    scene = boxes([[ahead[0], ahead[1], e.heading, 4.0, 2.0, 0.0, 1.5, VEHICLE]])
    frame = render(SPEC, scene, "Town01", e.position, e.heading)
    # at 11.7 m the 1.5 m tall box spans rows 80 + f * 0.8 / 11.7 .. 80 + f * 2.3 / 11.7 (99..134)
    centre = frame.depth[115, SPEC.crop // 2]
    assert abs(centre - (15.0 - 2.0 - SPEC.mount_x)) < 0.05          # the box's rear face, planar depth
    assert frame.semantics[115, SPEC.crop // 2] == VEHICLE
    assert frame.semantics[85, SPEC.crop // 2] != VEHICLE             # above its roof
    assert frame.depth[2, SPEC.crop // 2] == SKY_DEPTH                # sky above
    below = frame.semantics[-5, SPEC.crop // 2]
    assert below == ROAD                                              # the road just ahead, below the horizon


def test_red_light_class_only_when_red_or_yellow_and_weather_leaves_labels():
    world = empty_world("Town01")
    light = world.town.lights[0]
    lane = world.town.lanes[light.lanes[0]]
    place_ego(world, lane.uid, max(lane.length - 30.0, 1.0))
    sem = {}
    for state in ("red", "green"):
        world.light_states = lambda s=state: {l.id: s for l in world.town.lights}
        b = scene_boxes(world)
        sem[state] = render(SPEC, b, "Town01", world.ego.position, world.ego.heading)
    assert (sem["red"].semantics == RED_LIGHT).any() and not (sem["green"].semantics == RED_LIGHT).any()
    b = scene_boxes(world)
    clear = render(SPEC, b, "Town01", world.ego.position, world.ego.heading, Weather("Cloudy", "Noon"), seed=1)
    rain = render(SPEC, b, "Town01", world.ego.position, world.ego.heading, Weather("HardRain", "Night"), seed=1)
    again = render(SPEC, b, "Town01", world.ego.position, world.ego.heading, Weather("HardRain", "Night"), seed=1)
    assert np.array_equal(clear.depth, rain.depth) and np.array_equal(clear.semantics, rain.semantics)
    assert rain.rgb.mean() < clear.rgb.mean() - 20                    # night and rain are darker
    assert np.array_equal(rain.rgb, again.rgb)                       # deterministic per seed
    assert clear.rgb.shape == (160, 704, 3) and clear.rgb.dtype == np.uint8


def test_at_the_stop_line_the_camera_sees_its_own_light_and_no_other_lamp():
    """The near head leaves the view before the stop line; the far head shows the state, and the
    crossing arms' heads (red while the ego's is green) show only their housing."""
    world = empty_world("Town01")
    lane = world.town.lanes[signal_lane(world.town)]
    own = world.town.gates[lane.gate].light
    place_ego(world, lane.uid, lane.length - 3.5)   # the bumper about 1 m before the line
    for state, others in (("red", "green"), ("green", "red")):
        world.light_states = lambda: {l.id: state if l.id == own else others for l in world.town.lights}
        frame = render(SPEC, scene_boxes(world), "Town01", world.ego.position, world.ego.heading)
        r, g, b = (frame.rgb[..., k].astype(int) for k in range(3))
        lit_red, lit_green = (r > 150) & (r > 3 * g), (g > 150) & (g > 2 * r)
        labelled = frame.semantics == RED_LIGHT
        if state == "red":
            assert lit_red.sum() >= 6 and not lit_green.any()
            assert labelled.sum() >= 12 and np.median(frame.depth[labelled]) > 15.0   # the far head
        else:
            assert lit_green.sum() >= 6 and not lit_red.any() and not labelled.any()


def test_walkers_occlude_the_road_behind_them():
    world, lane = ego_on_road()
    e = world.ego
    p = e.position + 10.0 * np.array([np.cos(e.heading), np.sin(e.heading)])
    scene = boxes([[p[0], p[1], 0.0, 0.6, 0.6, 0.0, 1.8, PEDESTRIAN]])
    frame = render(SPEC, scene, "Town01", e.position, e.heading)
    col = frame.semantics[:, SPEC.crop // 2]
    rows = np.flatnonzero(col == PEDESTRIAN)
    assert len(rows) > 5
    d = frame.depth[rows, SPEC.crop // 2]
    assert np.isclose(np.median(d), 10.0 - 0.3 - SPEC.mount_x, atol=0.05)   # its near face
    assert d.min() >= 10.0 - 0.3 - SPEC.mount_x - 0.05                    # (the top row sees its head)


def test_render_command_writes_every_sensor_image(tmp_path):
    from drivebench.cli.render_sensors import render_route
    paths = render_route("mini", "2", 5, tmp_path)
    kinds = sorted(p.name.split("_step5_")[1] for p in paths)
    assert kinds == ["bev.png", "bev_semantics.png", "depth.png", "rgb.png", "semantics.png"]
    assert all(p.stat().st_size > 1000 for p in paths)


def test_a_stop_sign_shows_its_red_face_to_traffic_approaching_it():
    world = empty_world("Town01")
    lane = world.town.lanes[signal_lane(world.town, "stop")]
    place_ego(world, lane.uid, max(lane.length - 14.0, 1.0))
    frame = render(SPEC, scene_boxes(world), "Town01", world.ego.position, world.ego.heading)
    r, g, b = (frame.rgb[..., k].astype(int) for k in range(3))
    red = (r > 120) & (r > 3 * g) & (r > 3 * b)
    assert red.sum() > 20                                     # the plate's red field
    white = (r > 150) & (np.abs(r - g) < 10) & (np.abs(r - b) < 10) & (frame.depth < 20)
    rows, cols = np.nonzero(red)
    near_plate = white[rows.min():rows.max() + 1, cols.min():cols.max() + 1]
    assert near_plate.any()                                   # and its white rim


def ground_light_at_pixels(frame, world, rows, cols):
    from drivebench.sensors.ground_paint import LIGHT_SCALE, town_paint
    rays = pixel_rays(SPEC)
    e = world.ego
    cam = e.position + SPEC.mount_x * np.array([np.cos(e.heading), np.sin(e.heading)])
    t = frame.depth[rows, cols] * rays["scale"][cols]
    a = rays["az"][cols] + e.heading
    x, y = cam[0] + t * np.cos(a), cam[1] + t * np.sin(a)
    paint = town_paint(world.town.name)
    return paint.light[((paint.y1 - y) * LIGHT_SCALE).astype(int), ((x - paint.x0) * LIGHT_SCALE).astype(int)]


def test_street_lamps_light_the_road_at_night_only():
    world, lane = ego_on_road("Town01", s=5.0)
    b = scene_boxes(world)
    night = render(SPEC, b, "Town01", world.ego.position, world.ego.heading, Weather("Cloudy", "Night"))
    noon = render(SPEC, b, "Town01", world.ego.position, world.ego.heading, Weather("Cloudy", "Noon"))
    rows, cols = np.nonzero((night.semantics == ROAD) & (night.depth > 20) & (night.depth < 45))
    lit = ground_light_at_pixels(night, world, rows, cols)
    bright = lambda f, m: f.rgb[rows[m], cols[m]].astype(float).mean()
    under, away = lit > 0.5, lit < 0.02
    assert under.sum() > 20 and away.sum() > 20
    assert bright(night, under) > 1.5 * bright(night, away)   # pools of light under the lamps
    assert abs(bright(noon, under) - bright(noon, away)) < 15  # by day the road is even


def test_a_long_barrier_is_drawn_though_its_centre_is_out_of_range():
    world, lane = ego_on_road()
    e = world.ego
    fwd, left = np.array([np.cos(e.heading), np.sin(e.heading)]), np.array([-np.sin(e.heading), np.cos(e.heading)])
    centre = e.position + fwd * 200.0 + left * 4.0          # 420 m long: from 10 m behind to 410 m ahead
    barrier = boxes([[centre[0], centre[1], e.heading, 420.0, 0.5, 0.0, 1.0, 0]])
    with_it = render(SPEC, barrier, "Town01", e.position, e.heading)
    without = render(SPEC, boxes([]), "Town01", e.position, e.heading)
    changed = with_it.depth < without.depth - 0.01
    assert changed[:, :SPEC.crop // 2].sum() > 2000            # on the left, from beside the ego onwards
    assert not changed[:, SPEC.crop // 2 + 40:].any()          # and nowhere on the right
