"""Route files, dense planning and the shipped suites."""
import numpy as np
import pytest

from drivebench.routing.planner import RoutePlanningError, lane_path, plan_route
from drivebench.routing.route_file import RouteFileError, RouteSpec, read_routes, write_routes
from drivebench.routing.suites import LONGEST6_LENGTHS, load_suite, select_routes
from drivebench.routing.weather import DAYLIGHTS, WEATHERS, Weather
from drivebench.routing.generate import route_key
from drivebench.world.towns import load_town


def test_route_file_roundtrip(tmp_path):
    r = RouteSpec("7", "Town01", np.array([[0.0, 1.0, 90.0], [3.0, 4.0, 0.0]]), Weather("HardRain", "Noon"))
    path = tmp_path / "r.xml"
    write_routes(path, [r])
    back = read_routes(path)[0]
    assert back.id == "7" and back.town == "Town01" and back.weather.id == "HardRainNoon"
    assert np.allclose(back.waypoints, r.waypoints)
    assert np.isclose(back.length, np.hypot(3, 3))


@pytest.mark.parametrize("text, fragment", [
    ("<routes><route id='0' town='Town01'>", "not well-formed"),
    ("<routes><route id='0' town='Town01'><waypoint x='1' y='2' yaw='0'/><weather id='CloudyNoon'/></route></routes>",
     "at least 2"),
    ("<routes><route id='0' town='Town01'><waypoint x='1' y='a'/><waypoint x='1' y='2'/>"
     "<weather id='CloudyNoon'/></route></routes>", "waypoint #0"),
    ("<routes><route id='0' town='Town01'><waypoint x='1' y='2'/><waypoint x='1' y='2'/></route></routes>",
     "weather"),
    ("<routes><route id='0' town='Town01'><waypoint x='1' y='2'/><waypoint x='1' y='2'/>"
     "<weather id='Sunny'/></route></routes>", "Sunny"),
])
def test_bad_route_files_name_file_and_field(tmp_path, text, fragment):
    path = tmp_path / "bad.xml"
    path.write_text(text)
    with pytest.raises(RouteFileError, match=fragment) as err:
        read_routes(path)
    assert "bad.xml" in str(err.value)


def test_unknown_route_id_is_named():
    with pytest.raises(RouteFileError, match="99"):
        select_routes(load_suite("mini"), "1,99")
    assert [r.id for r in select_routes(load_suite("longest6-like"), "0,3-5")] == ["0", "3", "4", "5"]


def test_lane_path_prefers_short_and_loops():
    town = load_town("Town01")
    path = lane_path(town, 0, 0)
    assert path[0] == 0 and path[-1] == 0 and len(path) > 2
    with pytest.raises(RoutePlanningError, match="not within"):
        plan_route(town, np.array([[1e4, 1e4, 0.0], [0.0, 0.0, 0.0]]))


@pytest.mark.parametrize("suite", ["mini", "longest6-like"])
def test_every_dense_route_is_connected(suite):
    for r in load_suite(suite):
        town = load_town(r.town)
        dense = plan_route(town, r.waypoints)
        step = np.linalg.norm(np.diff(dense.points, axis=0), axis=1)
        assert step.max() < 1.05, r.id
        for a, b in zip(dense.lanes[:-1], dense.lanes[1:]):
            la = town.lanes[a]
            assert b in la.successors or b in (la.left, la.right), (r.id, la.index, town.lanes[b].index)
        turn = np.abs(np.angle(np.exp(1j * np.diff(dense.headings))))
        assert turn.max() < np.radians(30), r.id  # no U-turns or kinks
        assert dense.length > 0.95 * r.length


def test_longest6_like_suite_shape():
    routes = load_suite("longest6-like")
    assert len(routes) == 36
    towns = [r.town for r in routes]
    assert all(towns.count(t) == 6 for t in LONGEST6_LENGTHS)
    pairs = {(r.weather.weather, r.weather.daylight) for r in routes}
    assert len(pairs) == 36 and {w for w, _ in pairs} == set(WEATHERS) and {d for _, d in pairs} == set(DAYLIGHTS)
    lengths = np.array([r.length for r in routes])
    assert 1300 < lengths.mean() < 1800 and lengths.min() >= 700 and lengths.max() <= 2800
    for r in routes:
        lo, hi = LONGEST6_LENGTHS[r.town]
        assert lo <= r.length <= hi


def test_training_and_mini_suites():
    ev, tr, mini = load_suite("longest6-like"), load_suite("training"), load_suite("mini")
    assert sum(r.length for r in tr) >= 3 * sum(r.length for r in ev)
    assert not {route_key(r.waypoints) for r in ev} & {route_key(r.waypoints) for r in tr}
    assert {r.town for r in tr} == {r.town for r in ev}
    assert len({r.weather.id for r in tr}) > 12
    assert len(mini) == 6 and len({r.town for r in mini}) == 6
    assert all(300 <= r.length <= 500 for r in mini)


def test_a_lane_change_is_made_early_in_the_road_not_in_its_queue():
    """Each change is centred LANE_CHANGE_LEAD m after the road is entered (or spread evenly on a
    short road), so a route is in its turning lane before the queue at the stop line."""
    from drivebench.routing.planner import LANE_CHANGE_LEAD, _pieces
    town = load_town("Town05")
    lane = next(l for l in town.lanes if l.kind == "road" and l.length > 70 and l.left is not None
                and town.lanes[l.left].kind == "road" and town.lanes[l.left].length > 70)
    pieces = _pieces(town, [lane.uid, lane.left], 0.0, (lane.left, 60.0))
    assert pieces[0][:2] == [lane.uid, 0.0] and pieces[0][2] == pytest.approx(LANE_CHANGE_LEAD)
    short = _pieces(town, [lane.uid, lane.left], lane.length - 20.0, (lane.left, lane.length - 1.0))
    assert short[0][2] == pytest.approx(lane.length - 10.0)   # 20 m left: the middle of it
