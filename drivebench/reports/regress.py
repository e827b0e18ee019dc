"""`drivebench regress`: the CI gate. Fails when the driving score drops by more than allowed, and
whenever the two runs cannot be compared (another agent, suite, seed or penalties; missing or
extra routes), so that it never passes by mistake.

A learned agent's closed loop turns a float rounding of another CPU into other routes (a mini DS
moved 14.0 -> 10.8 with the same weights and code on another machine), so a fixed tolerance either
fails on noise or is too loose everywhere. With `--noise RUN...` (the baseline's command with the
network's output jittered by a float rounding, `--agent-option jitter_seed=K`) the allowed drops are
at least the one-sided prediction bound of a new run from the suite scores of the baseline and those
runs (Student's t at `--noise-alpha`, times their std and sqrt(1 + 1/n)); few noise runs give a wide
bound, as they should. Routes are gated one by one only where every run ends them alike: a route
some run ends otherwise is a mixture (finished in most runs, blocked early in a few), not a normal
draw, and a bound from a few runs does not hold for it (session 40: the shipped LightFuser's `mini`
route 1, RC 100 in six runs and 68.7 in one, a normal bound of 29.6, ended blocked at 14.6 on another
machine with nothing changed), so such a route counts only through the suite's score.

With `--max-rc-drop` the route completion is gated the same way, for the suite and each route. A
learned driver's DS moves with every collision a float rounding adds or removes, while whether it
finishes a route often does not move at all (the shipped LightFuser on `mini`: DS std 5.4 across its
baseline and jittered runs, the same RC on four routes in every one), so a driver that newly gets stuck on such a
route fails the gate even where its DS is too chaotic to tell.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

from drivebench.environment import environment_differences
from drivebench.reports.tables import load_run
from drivebench.scoring.statistics import route_frame

STEADY = 0.01   # [points] a route's std over the baseline and its noise runs up to this: it ends alike in each

# run.json fields two runs must share to be compared (the checkpoint may differ: that is what is gated)
COMPARABLE_KEYS = ("agent", "suite_digest", "seed", "repetitions", "penalties", "scoring_rules", "scenarios",
                   "scenario_digest", "traffic", "contact_model", "ego_model")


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
    controllers = [run.get("agent_provenance", {}).get("controller") for run in (base_run, new_run)]
    if controllers[0] != controllers[1]:   # the rules that turn plans into control (agents/driving/controller.py)
        lines.append(f"controller version: baseline {controllers[0]}, results {controllers[1]} (different)")
    return lines


def _environment_line(base_run: dict, new_run: dict) -> list[str]:
    """Where the two runs' hosts differ (CPU, libraries), when both recorded theirs: a learned agent's
    routes differ across hosts with nothing else changed, which is what the noise runs allow for."""
    differences = environment_differences(base_run.get("environment"), new_run.get("environment"))
    return [f"host: {'; '.join(differences)}"] if differences else []


# each gated metric: its column in the per-route table, its global score in the leaderboard's record,
# the report's name for it and the option that sets its allowed drop
METRICS = {"DS": ("score_composed", "driving score", "--max-ds-drop"),
           "RC": ("score_route", "route completion", "--max-rc-drop")}


def _global(res: dict, metric: str = "DS") -> float:
    """A run's global DS or RC, as the leaderboard records it (`score_composed`, `score_route`)."""
    return res["_checkpoint"]["global_record"]["scores"][METRICS[metric][0]]


@dataclass(frozen=True)
class Noise:
    """The spread of scores over the baseline and its jittered re-runs: a new run with nothing
    changed is another draw of them, so it is gated against their mean, not the baseline's draw."""
    suite: dict[str, list[float]]  # each metric's global score over them ("DS", "RC"), the baseline's first
    route_mean: pd.DataFrame       # mean of each (route, repetition)'s DS and RC over them
    route_std: pd.DataFrame        # std of each (route, repetition)'s DS and RC over them

    @property
    def runs(self) -> int:
        return len(self.suite["DS"])

    def mean(self, metric: str = "DS") -> float:
        return float(np.mean(self.suite[metric]))

    def std(self, metric: str = "DS") -> float:
        return float(np.std(self.suite[metric], ddof=1))

    def moved(self, metric: str = "DS") -> pd.Series:
        """Per (route, repetition), whether any of the runs ended it otherwise than the rest: such a route's
        score under float noise is not a normal draw (the shipped LightFuser's `mini` route 1: RC 100 in six
        runs, 68.7 in one, 14.6 on another CPU, blocked), so no bound from a few runs holds for it alone."""
        return self.route_std[metric].fillna(0.0) > STEADY

    def factor(self, alpha: float) -> float:
        """Standard deviations a new run may fall below the mean with probability alpha (prediction
        bound of a normal sample of `runs`, std estimated from them)."""
        return t_quantile(1 - alpha, self.runs - 1) * math.sqrt(1 + 1 / self.runs)


def t_quantile(p: float, df: int) -> float:
    """x with P(T <= x) = p for Student's t with df degrees of freedom (p > 0.5), by bisection on its
    CDF integrated numerically (no scipy in the dependencies)."""
    logc = math.lgamma((df + 1) / 2) - math.lgamma(df / 2) - 0.5 * math.log(df * math.pi)

    def cdf(x: float) -> float:
        t = np.linspace(0.0, x, 20001)
        pdf = np.exp(logc - (df + 1) / 2 * np.log1p(t * t / df))
        return 0.5 + float(np.sum((pdf[1:] + pdf[:-1]) * np.diff(t)) / 2)

    lo, hi = 0.0, 1.0
    while cdf(hi) < p:
        hi *= 2
    for _ in range(60):
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if cdf(mid) < p else (lo, mid)
    return (lo + hi) / 2


def _by_route(records: list) -> pd.DataFrame:
    """The per-route table indexed by (route, repetition)."""
    return route_frame(records).set_index(["route", "repetition"])


def read_noise(baseline: str, base_run: dict, base_res: dict, base_frame: pd.DataFrame, folders: list[str]) -> Noise:
    """The noise runs, each checked to be the baseline's command and weights on the same routes."""
    suite = {metric: [_global(base_res, metric)] for metric in METRICS}
    frames = [base_frame[list(METRICS)]]
    digest = base_run.get("agent_provenance", {}).get("weights_sha256")
    for folder in folders:
        res, run, rec = load_run(folder)
        for key in COMPARABLE_KEYS:
            if run.get(key) != base_run.get(key):
                raise ValueError(f"{folder}/run.json: a noise run must repeat the baseline's command, but {key} is "
                                 f"{run.get(key)!r} against the baseline's {base_run.get(key)!r} ({baseline})")
        if run.get("agent_provenance", {}).get("weights_sha256") != digest:
            raise ValueError(f"{folder}/run.json: driven by weights "
                             f"{run.get('agent_provenance', {}).get('weights_sha256')}, the baseline by {digest}; "
                             "re-make the noise runs with the baseline's weights")
        frame = _by_route(rec)[list(METRICS)] if rec else pd.DataFrame(columns=list(METRICS))
        if set(frame.index) != set(base_frame.index) or res["_checkpoint"]["progress"][0] < len(base_frame):
            raise ValueError(f"{folder}: a noise run must hold every route of the baseline ({len(base_frame)}), "
                             f"it holds {len(frame)}; finish it with --resume")
        for metric in METRICS:
            suite[metric].append(_global(res, metric))
        frames.append(frame)
    stacked = pd.concat(frames, keys=range(len(frames)), names=["run"])
    by_route = stacked.groupby(level=["route", "repetition"])
    return Noise(suite, by_route.mean(), by_route.std(ddof=1))


def _route_failures(table: pd.DataFrame, metric: str) -> list[str]:
    """One line per route whose `metric` fell from its reference (column METRIC_ref) by more than its
    allowance (column METRIC_allowed): the per-route gate of DS and of RC alike."""
    ref, new, allowed = f"{metric}_ref", f"{metric}_new", f"{metric}_allowed"
    drop = table[ref] - table[new]
    return [f"route {route} (rep {rep}, {row['town']}): {metric} {row[ref]:.1f} -> {row[new]:.1f} "
            f"(-{row[ref] - row[new]:.1f} > allowed {row[allowed]:.1f}), now {row['status_new']}"
            for (route, rep), row in table[drop > table[allowed]].iterrows()]


@dataclass(frozen=True)
class SuiteBar:
    """Where a metric's suite score fails: `allowed` below `reference`, and why."""
    reference: float
    allowed: float
    why: str
    failure: str | None


def _suite_bar(metric: str, base_res: dict, new_res: dict, spread: Noise | None, k: float,
               max_drop: float) -> SuiteBar:
    """The suite-level gate of one metric: the new run's global score against the noise's mean (the
    baseline's without noise runs), allowed at least `max_drop` or the noise's prediction bound."""
    _, name, option = METRICS[metric]
    reference = spread.mean(metric) if spread else _global(base_res, metric)
    allowed = max(max_drop, k * spread.std(metric)) if spread else max_drop
    why = f"{option} {max_drop}" + (f" or {k:.2f} x the noise's std {spread.std(metric):.2f}" if spread else "")
    against = (f"the mean of the baseline and its noise runs, {reference:.3f}" if spread
               else f"the baseline's {reference:.3f}")
    new = _global(new_res, metric)
    failure = (f"{name} {new:.3f} is {reference - new:.3f} below {against}: more than {allowed:.3f} ({why})"
               if reference - new > allowed else None)
    return SuiteBar(reference, allowed, why, failure)


def _route_columns(table: pd.DataFrame, metric: str, spread: Noise | None, max_route_drop: float | None) -> None:
    """Adds METRIC_ref (the noise's per-route mean, else the baseline's) and, with a per-route
    allowance, METRIC_allowed (`max_route_drop`; inf on a route the noise runs end otherwise) to `table`."""
    base = table[f"{metric}_base"]
    table[f"{metric}_ref"] = (spread.route_mean[metric].reindex(table.index).fillna(base).round(3) if spread
                              else base)
    if max_route_drop is not None:
        moved = spread.moved(metric).reindex(table.index).fillna(False).to_numpy(bool) if spread else False
        table[f"{metric}_allowed"] = np.where(moved, np.inf, max_route_drop)


def _gate(metric: str, table: pd.DataFrame, base_res: dict, new_res: dict, spread: Noise | None, k: float,
          max_drop: float, max_route_drop: float | None) -> tuple[SuiteBar, list[str]]:
    """One metric's gate, for the suite and (with a per-route allowance) for each route; adds the
    metric's reference and allowance columns to `table` for the report (which ranks routes by DS_ref)."""
    bar = _suite_bar(metric, base_res, new_res, spread, k, max_drop)
    _route_columns(table, metric, spread, max_route_drop)
    per_route = _route_failures(table, metric) if max_route_drop is not None else []
    return bar, ([bar.failure] if bar.failure else []) + per_route


def _bar_line(metric: str, bar: SuiteBar, spread: Noise | None, alpha: float, per_route: bool) -> str:
    """The report's line on where one metric's gate lies and why: its reference (the noise runs'
    range and spread, else the baseline's score), the allowed drop and, with noise runs, the chance
    that a run with nothing changed fails it."""
    if spread:
        scores = spread.suite[metric]
        source = (f"over the baseline and {spread.runs - 1} jittered re-run(s) {min(scores):.2f}..{max(scores):.2f},"
                  f" mean {bar.reference:.2f}, std {spread.std(metric):.2f}")
        chance = f": a run with nothing changed falls there with probability {alpha:g}"
    else:
        source, chance = f"{bar.reference:.2f} (the baseline's)", ""
    ref_column = f"{metric}_ref" if spread else f"{metric}_base"
    moved = (f" (the {int(spread.moved(metric).sum())} route(s) the noise runs end otherwise, allowed inf, only "
             "through the suite)" if spread and per_route else "")
    routes = (f"; per route, more than {metric}_allowed below {ref_column} fails{moved}" if per_route
              else "; routes are not gated one by one")
    return (f"{METRICS[metric][1]}: {metric} {source}; allowed drop {bar.allowed:.2f} ({bar.why}), so a suite "
            f"{metric} below {bar.reference - bar.allowed:.2f} fails{chance}{routes}")


def regress(baseline: str, results: str, max_ds_drop: float, max_route_drop: float | None = None,
            allow_missing: bool = False, noise: list[str] | tuple[str, ...] = (),
            noise_alpha: float = 0.001, max_rc_drop: float | None = None) -> RegressResult:
    _check_drop("max-ds-drop", max_ds_drop)
    _check_drop("max-route-drop", max_route_drop)
    _check_drop("max-rc-drop", max_rc_drop)
    if not 0 < noise_alpha < 0.5:
        raise ValueError(f"--noise-alpha {noise_alpha}: a false-alarm probability between 0 and 0.5 (e.g. 0.001)")
    base_res, base_run, base_rec = load_run(baseline)
    new_res, new_run, new_rec = load_run(results)
    if not base_rec:
        raise ValueError(f"{baseline}: the baseline holds no finished route; gate against a finished run")
    failures = []
    for key in COMPARABLE_KEYS:
        if base_run.get(key) != new_run.get(key):
            hint = " (scored by other rules: re-make the baseline with this version)" if key == "scoring_rules" else ""
            failures.append(f"the runs differ in {key}: baseline {base_run.get(key)!r}, results "
                            f"{new_run.get(key)!r}{hint}")
    b = _by_route(base_rec)[["town", "DS", "RC", "IS", "status"]]
    if new_rec:
        n = _by_route(new_rec)[["DS", "RC", "IS", "status"]]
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
    table["RC_new"] = table["RC_new"].fillna(0.0)
    table["status_new"] = table["status_new"].fillna("missing")
    ds_base, ds_new = _global(base_res), _global(new_res)
    spread = read_noise(baseline, base_run, base_res, b, list(noise)) if noise else None
    k = spread.factor(noise_alpha) if spread else 0.0
    gated = {"DS": (max_ds_drop, max_route_drop)}   # metric -> (suite allowance, per-route allowance or None)
    if max_rc_drop is not None:
        gated["RC"] = (max_rc_drop, max_rc_drop)
    bars = {}
    for metric, (max_drop, max_drop_per_route) in gated.items():
        bars[metric], metric_failures = _gate(metric, table, base_res, new_res, spread, k, max_drop,
                                              max_drop_per_route)
        failures += metric_failures
    table["drop"] = table["DS_ref"] - table["DS_new"]
    if not spread:  # the reference is the baseline's own column
        table = table.drop(columns=[f"{metric}_ref" for metric in gated])
    worst = table.sort_values("drop", ascending=False).reset_index()
    lines = [f"baseline {baseline}: DS {ds_base:.3f} ({len(base_rec)} routes)",
             f"results  {results}: DS {ds_new:.3f} ({ds_new - ds_base:+.3f}, {len(new_rec)} routes)",
             *_weights_line(base_run, new_run), *_environment_line(base_run, new_run)]
    lines += [_bar_line(metric, bar, spread, noise_alpha, gated[metric][1] is not None) for metric, bar in bars.items()]
    lines += ["", "largest per-route drops:", worst.head(10).to_string(index=False), ""]
    lines += [f"FAIL: {f}" for f in failures] or ["PASS: no regression beyond the allowed drops"]
    return RegressResult(not failures, "\n".join(lines))
