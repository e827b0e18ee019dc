"""`drivebench regress`: the CI gate. Fails when the driving score drops by more than allowed, and
whenever the two runs cannot be compared (another agent, suite, seed or penalties; missing or
extra routes), so that it never passes by mistake."""
from __future__ import annotations

from dataclasses import dataclass

from drivebench.reports.tables import load_run
from drivebench.scoring.statistics import route_frame

# run.json fields two runs must share to be compared (the checkpoint may differ: that is what is gated)
COMPARABLE_KEYS = ("agent", "suite_digest", "seed", "repetitions", "penalties", "scenarios", "scenario_digest",
                   "traffic")


@dataclass(frozen=True)
class RegressResult:
    ok: bool
    report: str


def _check_drop(name: str, value: float | None) -> None:
    if value is not None and not value >= 0:
        raise ValueError(f"--{name} {value}: an allowed drop is a number >= 0")


def _weights_line(base_run: dict, new_run: dict) -> list[str]:
    """Which weights drove each run, when the agent named them (a change of weights is what the gate
    is for, so it is reported, not refused)."""
    old = base_run.get("agent_provenance", {}).get("weights_sha256")
    new = new_run.get("agent_provenance", {}).get("weights_sha256")
    if old is None and new is None:
        return []
    if old is None or new is None:
        return [f"weights: baseline {old or 'not recorded'}, results {new or 'not recorded'}"]
    lines = [f"weights: baseline {old}, results {new}" + (" (same)" if old == new else " (different)")]
    runtimes = [run.get("agent_provenance", {}).get("runtime") for run in (base_run, new_run)]  # read_run fills old runs
    if runtimes[0] != runtimes[1]:  # the same weights in another runtime: equal outputs to ~1e-7, not equal routes
        lines.append(f"network runtime: baseline {runtimes[0]}, results {runtimes[1]} (different)")
    return lines


def regress(baseline: str, results: str, max_ds_drop: float, max_route_drop: float | None = None,
            allow_missing: bool = False) -> RegressResult:
    _check_drop("max-ds-drop", max_ds_drop)
    _check_drop("max-route-drop", max_route_drop)
    base_res, base_run, base_rec = load_run(baseline)
    new_res, new_run, new_rec = load_run(results)
    if not base_rec:
        raise ValueError(f"{baseline}: the baseline holds no finished route; gate against a finished run")
    failures = []
    for key in COMPARABLE_KEYS:
        if base_run.get(key) != new_run.get(key):
            failures.append(f"the runs differ in {key}: baseline {base_run.get(key)!r}, results {new_run.get(key)!r}")
    b = route_frame(base_rec).set_index(["route", "repetition"])[["town", "DS", "RC", "IS", "status"]]
    if new_rec:
        n = route_frame(new_rec).set_index(["route", "repetition"])[["DS", "RC", "IS", "status"]]
    else:
        n = b[["DS", "RC", "IS", "status"]].iloc[0:0]
    missing = sorted(set(b.index) - set(n.index))
    extra = sorted(set(n.index) - set(b.index))
    if (missing or extra) and not allow_missing:
        for what, keys in (("missing from the results", missing), ("not in the baseline", extra)):
            if keys:
                shown = ", ".join(f"{r} (rep {k})" for r, k in keys[:10]) + (" ..." if len(keys) > 10 else "")
                failures.append(f"{len(keys)} route(s) {what}: {shown}; pass --allow-missing to gate anyway "
                                "(a missing route scores 0)")
    table = b.merge(n, left_index=True, right_index=True, how="left", suffixes=("_base", "_new"))
    table["DS_new"] = table["DS_new"].fillna(0.0)  # a route missing from the new run scores 0
    table["status_new"] = table["status_new"].fillna("missing")
    table["drop"] = table["DS_base"] - table["DS_new"]
    ds_base = base_res["_checkpoint"]["global_record"]["scores"]["score_composed"]
    ds_new = new_res["_checkpoint"]["global_record"]["scores"]["score_composed"]
    if ds_base - ds_new > max_ds_drop:
        failures.append(f"driving score fell {ds_base - ds_new:.3f} (from {ds_base:.3f} to {ds_new:.3f}), "
                        f"more than --max-ds-drop {max_ds_drop}")
    if max_route_drop is not None:
        for (route, rep), row in table[table["drop"] > max_route_drop].iterrows():
            failures.append(f"route {route} (rep {rep}, {row['town']}): DS {row['DS_base']:.1f} -> {row['DS_new']:.1f} "
                            f"(-{row['drop']:.1f} > --max-route-drop {max_route_drop}), now {row['status_new']}")
    worst = table.sort_values("drop", ascending=False).reset_index()
    lines = [f"baseline {baseline}: DS {ds_base:.3f} ({len(base_rec)} routes)",
             f"results  {results}: DS {ds_new:.3f} ({ds_new - ds_base:+.3f}, {len(new_rec)} routes)",
             *_weights_line(base_run, new_run), "", "largest per-route drops:", worst.head(10).to_string(index=False), ""]
    lines += [f"FAIL: {f}" for f in failures] or ["PASS: no regression beyond the allowed drops"]
    return RegressResult(not failures, "\n".join(lines))
