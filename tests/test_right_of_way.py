"""One yield rule for NPCs and the expert, on hand-made gaps."""
import numpy as np

from drivebench.world.right_of_way import YieldRule
from drivebench.world.traffic import DriverParams


def test_yield_rule_on_known_gaps():
    rule = YieldRule(merge_clear=10.0, min_distance=15.0, gap_time=4.0)
    none = np.zeros(0)
    assert not rule.must_yield(none, none, none)
    assert rule.must_yield([9.9], none, none)                  # a rear inside the merge zone
    assert not rule.must_yield([10.1], none, none)
    assert rule.must_yield(none, [14.0], [0.0])                # close, even standing
    assert rule.must_yield(none, [30.0], [8.0])                # there in 3.75 s < 4 s
    assert not rule.must_yield(none, [30.0], [7.0])            # 4.3 s away


def test_the_expert_is_the_npc_rule_plus_a_named_margin():
    from agents.expert.hazards import YIELD_MARGIN
    npc = DriverParams().yield_rule
    expert = npc.with_margin(YIELD_MARGIN)
    assert YIELD_MARGIN > 0
    assert expert.merge_clear == npc.merge_clear + YIELD_MARGIN and expert.gap_time == npc.gap_time
    assert expert.must_yield([npc.merge_clear + 0.5 * YIELD_MARGIN], [], [])   # more cautious, never less
    assert not npc.must_yield([npc.merge_clear + 0.5 * YIELD_MARGIN], [], [])
