"""`drivebench regress`: the CI gate. Fails when the driving score drops by more than allowed."""
from __future__ import annotations

from dataclasses import dataclass


from drivebench.reports.tables import load_run
from drivebench.scoring.statistics import route_frame


@dataclass(frozen=True)
class RegressResult:
    ok: bool
    report: str


def regress(baseline: str, results: str, max_ds_drop: float, max_route_drop: float | None = None) -> RegressResult:
    base_res, _, base_rec = load_run(baseline)
    new_res, _, new_rec = load_run(results)
    ds_base = base_res["_checkpoint"]["global_record"]["scores"]["score_composed"]
    ds_new = new_res["_checkpoint"]["global_record"]["scores"]["score_composed"]
    b = route_frame(base_rec).set_index(["route", "repetition"])[["town", "DS", "RC", "IS", "status"]]
    n = route_frame(new_rec).set_index(["route", "repetition"])[["DS", "RC", "IS", "status"]]
    table = b.merge(n, left_index=True, right_index=True, how="left", suffixes=("_base", "_new"))
    table["DS_new"] = table["DS_new"].fillna(0.0)  # a route missing from the new run scores 0
    table["status_new"] = table["status_new"].fillna("missing")
    table["drop"] = table["DS_base"] - table["DS_new"]
    failures = []
    if ds_base - ds_new > max_ds_drop:
        failures.append(f"driving score fell {ds_base - ds_new:.3f} (from {ds_base:.3f} to {ds_new:.3f}), "
                        f"more than --max-ds-drop {max_ds_drop}")
    if max_route_drop is not None:
        bad = table[table["drop"] > max_route_drop]
        for (route, rep), row in bad.iterrows():
            failures.append(f"route {route} (rep {rep}, {row['town']}): DS {row['DS_base']:.1f} -> {row['DS_new']:.1f} "
                            f"(-{row['drop']:.1f} > --max-route-drop {max_route_drop}), now {row['status_new']}")
    worst = table.sort_values("drop", ascending=False).reset_index()
    lines = [f"baseline {baseline}: DS {ds_base:.3f}", f"results  {results}: DS {ds_new:.3f} ({ds_new - ds_base:+.3f})",
             "", "largest per-route drops:", worst.head(10).to_string(index=False), ""]
    lines += [f"FAIL: {f}" for f in failures] or ["PASS: no regression beyond the allowed drops"]
    return RegressResult(not failures, "\n".join(lines))
