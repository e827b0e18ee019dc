"""Session 39/40: Table 4's rows after the DAgger-2 pair ships (run in the ship-dagger2 worktree once the
shipped pair's controller-2 three-seed groups exist). Usage: python runs/ship_table4.py TEACHER_C2_GROUP STUDENT_C2_GROUP"""
import json
import sys
from pathlib import Path

teacher_c2, student_c2 = sys.argv[1], sys.argv[2]
p = Path("docs/results/groups.json")
g = json.loads(p.read_text())
titles = {x["title"] for x in g["groups"]}
assert teacher_c2 in titles and student_c2 in titles, "make the three-seed groups first"
table = next(t for t in g["tables"] if t["title"].startswith("Table 4 analogue"))
rows = table["rows"]
by = {r["label"]: r for r in rows}
old_t, old_s = "TransFuser teacher (shipped: one DAgger iteration)", "LightFuser (curriculum, shipped)"
new_t, new_s = ("TransFuser teacher, DAgger-2 (candidate teacher_lamps_dagger2_s0)",
                "LightFuser (curriculum), DAgger-2 (candidate student_lamps_dagger2_curriculum_s0)")
T, S = "TransFuser teacher (shipped since session 39: two DAgger iterations)", "LightFuser (curriculum, shipped since session 39)"
T1, S1 = "TransFuser teacher, one DAgger iteration (shipped sessions 31-39)", "LightFuser (curriculum), one DAgger iteration (shipped sessions 31-39)"
by[new_t]["label"], by[new_s]["label"] = T, S
by[new_s]["target"]["of"] = T
by[old_t].update(label=T1, group=teacher_c2)
by[old_s].update(label=S1, group=student_c2)
by[old_s]["target"]["of"] = T1
order = [rows[0], by[new_t], by[new_s], by[old_t], by[old_s]]
table["rows"] = order + [r for r in rows if r not in order]
p.write_text(json.dumps(g, indent=2, ensure_ascii=False) + "\n")
print("Table 4 rows:", [r["label"] for r in table["rows"]][:6])

cap = table["caption"]
a = cap.index("The shipped rows are the weights")
b = cap.index("The first shipped pair (teacher")
cap = cap[:a] + (
    "The shipped rows are the weights `drivebench evaluate --agent transfuser|lightfuser` loads since session 39 "
    "(`agents/weights`): the DAgger-2 teacher `teacher_lamps_dagger2_s0` (teacher_lamps_s0's recipe on "
    "`data/train_lamps_s0` plus two DAgger iterations' frames: `data/train_lamps_dagger_t0`, teacher_lamps_s0 "
    "driving 21 training routes, and `data/train_lamps_dagger_t1`, the one-DAgger teacher driving 20 others, the "
    "expert labelling; trained in session 34, evaluated in sessions 34-36) and the curriculum student distilled "
    "from it on the same frames (`student_lamps_dagger2_curriculum_s0`, sessions 35-36; evaluated in sessions "
    "36-38), both driven with controller 2; one training seed. They replaced the one-DAgger pair "
    "(`teacher_lamps_dagger_s0`, `student_lamps_dagger_curriculum_s0`, shipped sessions 31-39, its rows driven "
    "with controller 2 in sessions 35-40; with controller 1 in sessions 26-31: teacher 12.86 +- 1.29, student "
    "12.16 +- 1.49) by the rule registered in \"Analysis: session 35\". ") + cap[b:]
c0 = cap.index("The DAgger-2 rows (sessions 34-38)")
c1 = cap.index("The fusion baselines")
cap = cap[:c0] + cap[c1:]
table["caption"] = cap
p.write_text(json.dumps(g, indent=2, ensure_ascii=False) + "\n")
print(cap[:300])
