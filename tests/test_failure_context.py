"""benchmarks/failure_context.py: how long a contact had lasted, and what a route ended touching."""
import numpy as np

from tests.benchmark_scripts import load_benchmark

fc = load_benchmark("failure_context")


def contact(kind, ident):
    return {"other_type": "layout", "other_id": ident, "other_kind": kind, "position": [0.0, 0.0]}


def trace(events, steps=10):
    return {"time": np.arange(steps) * 0.1, "speed": np.linspace(3.0, 0.0, steps), "events": events}


def test_a_recount_is_told_from_a_new_impact():
    events = [{"step": k, "contacts": [contact("building", 7)]} for k in (2, 3, 4, 6)]
    assert fc.touching_for(events, 7, 4) == 2        # touching since step 2, without a break
    assert fc.touching_for(events, 7, 6) == 0        # step 5 broke it: a new impact
    assert fc.object_of("Agent collided against object with type=static.light_pole and id=92 at (x=1)") == \
        ("light_pole", 92)


def test_a_route_ending_pressed_against_a_wall_names_it_and_for_how_long():
    events = [{"step": k, "contacts": [contact("sidewalk", 1)] + ([contact("building", 7)] if k >= 4 else [])}
              for k in range(1, 10)]
    kind, seconds, came_at = fc.final_contact(trace(events))
    assert (kind, round(seconds, 1)) == ("building", 0.5) and came_at > 1.0   # steps 4-9; sidewalks do not count
    assert fc.final_contact(trace(events[:-1]))[0] == ""                        # the last step touched nothing
