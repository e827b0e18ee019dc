"""The grid resumes across machines: committed weights count as a finished run, data is collected
again only for a job that still needs it."""
import functools
import json
from pathlib import Path

from tests.benchmark_scripts import load_benchmark

run_grid = load_benchmark("run_grid")


def ship(folder: Path, name: str, run: str) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    (folder / f"{name}.json").write_text(json.dumps({"run": run}))
    weights = folder / f"{name}.safetensors"
    weights.write_bytes(b"weights")
    return weights


def test_committed_weights_are_found_by_the_run_they_came_from(tmp_path):
    weights = ship(tmp_path, "transfuser_compact", "/elsewhere/checkpoints/teacher_lamps_s0")
    (tmp_path / "lightfuser_compact.json").write_text(json.dumps({"run": "checkpoints/student_s0"}))
    assert run_grid.committed_weights("teacher_lamps_s0", tmp_path) == weights
    assert run_grid.committed_weights("teacher_lamps_s1", tmp_path) is None
    assert run_grid.committed_weights("student_s0", tmp_path) is None      # card without its weights
    candidate = ship(tmp_path / "candidates", "lightfuser_compact", "checkpoints/student_lamps_s0")
    assert run_grid.committed_weights("student_lamps_s0", tmp_path) == candidate   # committed, not yet shipped


def test_data_is_collected_again_only_for_an_unfinished_job(tmp_path):
    collect = run_grid.Job("d", ["collect", "--out", str(tmp_path / "data" / "d")], "data/d", "collect")
    train = run_grid.Job("t", ["train", "--data", str(tmp_path / "data" / "d")], "checkpoints/t", "train")
    other = run_grid.Job("u", ["train", "--data", str(tmp_path / "data" / "e")], "checkpoints/u", "train")
    assert run_grid.needed_later(collect, [train, other], tmp_path)
    (tmp_path / "checkpoints" / "t").mkdir(parents=True)
    (tmp_path / "checkpoints" / "t" / "last.json").write_text(json.dumps({"epoch": 30}))
    assert not run_grid.needed_later(collect, [train, other], tmp_path)
    assert not run_grid.needed_later(collect, [], tmp_path)


def test_the_grid_starts_with_the_first_pair_then_the_data_and_the_teacher_on_todays_world(tmp_path):
    grid = run_grid.jobs(tmp_path)
    names = [job.name for job in grid]
    shipped = [job for job in grid if "_shipped_" in job.name]
    assert names[:len(shipped)] == [job.name for job in shipped] and len(shipped) == 2 * len(run_grid.EVAL_SEEDS)
    assert not any("--contact-model" in job.argv for job in shipped)      # the world's default, as users run it
    collects = [job for job in grid if job.kind == "collect" and "--driver" not in job.argv]   # train_lamps_s0's frames
    assert collects and all(job.argv[job.argv.index("--contact-model") + 1] == "pin" for job in collects)
    dagger = [job for job in grid if "--driver" in job.argv]                # a driver in the evaluation's world
    assert dagger and not any("--contact-model" in job.argv for job in dagger)
    pinned = [Path(job.argv[job.argv.index("--checkpoint") + 1]).name for job in shipped]   # the first shipped pair
    assert set(pinned) == {"teacher_s0.safetensors", "student_curriculum_s0.safetensors"}
    assert names[len(shipped):len(shipped) + 2] == [run_grid.LAMPS_DATA, "teacher_lamps_s0"]
    assert len(names) == len(set(names))
    student = next(job for job in run_grid.jobs(tmp_path) if job.name == "student_lamps_curriculum_s0")
    teacher = student.argv[student.argv.index("--teacher") + 1]
    local = tmp_path / "checkpoints" / "teacher_lamps_s0" / "best.safetensors"
    assert teacher == str(run_grid.committed_weights("teacher_lamps_s0") or local)   # committed, else trained here


def test_the_driver_collects_only_routes_that_training_keeps():
    """The route-wise split drops a validation route's frames from every folder, DAgger's too."""
    from agents.training.dataset import route_split
    from drivebench.routing.suites import load_suite
    routes = run_grid.dagger_routes()
    dagger = next(job for job in run_grid.jobs(Path("/tmp")) if "--driver" in job.argv)
    assert dagger.argv[dagger.argv.index("--routes") + 1] == ",".join(routes) and len(routes) == 21
    split = route_split([str(route.id) for route in load_suite("training")], 0.15)   # --data's split
    assert {split[route] for route in routes} == {"train"} and routes[:2] == ["1000", "1010"]
    second = run_grid.dagger_routes(offset=3)   # the second iteration drives other training routes
    assert {split[route] for route in second} == {"train"} and not set(second) & set(routes)


def a_run_at_epoch(folder: Path, epoch: int) -> None:
    folder.mkdir(parents=True, exist_ok=True)
    for e in range(1, epoch + 1):
        (folder / f"epoch_{e:03d}.safetensors").write_bytes(f"weights {e}".encode())
    (folder / f"epoch_{epoch:03d}.state.pt").write_bytes(b"optimizer")
    (folder / "best.safetensors").write_bytes(b"best")
    (folder / "epochs.csv").write_text("epoch\n1\n")
    (folder / "last.json").write_text(json.dumps({"epoch": epoch, "weights": f"epoch_{epoch:03d}.safetensors",
                                                  "optimizer": f"epoch_{epoch:03d}.state.pt"}))


def test_an_unfinished_run_is_parked_in_git_and_put_back_on_the_next_machine(tmp_path):
    """A distillation is longer than a session: its newest epoch travels in git, and the next
    machine's job resumes from it, without overwriting a run that machine has made itself."""
    job = run_grid.Job("student_x", ["distill"], "checkpoints/student_x", "train")
    old, new, parked = tmp_path / "old", tmp_path / "new", tmp_path / "parked"
    a_run_at_epoch(old / job.output, 3)
    assert run_grid.park([job], old, parked) == [
        f"student_x: epoch 3 parked in {parked / 'student_x'} (0.0 MB)"]
    kept = sorted(f.name for f in (parked / "student_x").iterdir())
    assert kept == ["best.safetensors", "epoch_003.safetensors", "epoch_003.state.pt", "epochs.csv", "last.json"]
    (new / job.output).mkdir(parents=True)
    (new / job.output / "steps.csv").write_text("a step of an epoch that did not finish\n")
    assert run_grid.unpark(job, new, parked)
    restored = new / job.output
    assert sorted(f.name for f in restored.iterdir()) == kept
    assert (restored / "epoch_003.state.pt").read_bytes() == b"optimizer"
    a_run_at_epoch(restored, 5)                      # this machine went further: never replaced
    assert not run_grid.unpark(job, new, parked)
    assert json.loads((restored / "last.json").read_text())["epoch"] == 5
    a_run_at_epoch(old / job.output, int(run_grid.BUDGET[1]))   # finished: the parked copy goes
    assert run_grid.park([job], old, parked) == ["student_x: finished, its parked copy removed"]
    assert not (parked / "student_x").exists()


def test_parking_a_run_that_finishes_an_epoch_meanwhile_retries_and_stays_consistent(tmp_path, monkeypatch):
    """The trainer may replace last.json and delete the optimizer state it named while the run is
    being parked: the copy reads again, and the parked last.json names the files parked with it."""
    run, kept = tmp_path / "run", tmp_path / "kept"
    a_run_at_epoch(run, 3)
    real = run_grid.resume_files
    calls = []

    def racing(folder):
        last, files = real(folder)
        if not calls:                       # the trainer moves on to epoch 4 right after the first read
            a_run_at_epoch(folder, 4)
            (folder / "epoch_003.state.pt").unlink()
        calls.append(last["epoch"])
        return last, files
    monkeypatch.setattr(run_grid, "resume_files", racing)
    monkeypatch.setattr(run_grid.time, "sleep", lambda s: None)
    assert run_grid.copy_run(run, kept)[0] == 4 and calls == [3, 4]
    last = json.loads((kept / "last.json").read_text())
    assert (kept / last["weights"]).exists() and (kept / last["optimizer"]).exists() and last["epoch"] == 4
    assert not (tmp_path / "kept.tmp").exists()


def test_a_collection_is_checked_against_each_committed_manifest_of_it_only(tmp_path):
    for name in ("train_s0.csv", "train_s0.session16.csv", "train_s0_target75.csv", "train_s0_norecovery.x.csv"):
        (tmp_path / name).write_text("route\n")
    found = [p.name for p in run_grid.committed_manifests("train_s0", tmp_path)]
    assert found == ["train_s0.csv", "train_s0.session16.csv"]


def test_evaluations_whose_weights_are_here_go_before_a_collection_but_not_past_a_training_run(tmp_path):
    weights = ship(tmp_path / "w", "student", "student_s0")
    data = str(tmp_path / "data" / "d")
    collect = run_grid.Job("d", ["collect", "--out", data], "data/d", "collect")
    ready = run_grid.Job("e1", ["evaluate", "--checkpoint", str(weights)], "runs/e1", "evaluate")
    waiting = run_grid.Job("e2", ["evaluate", "--checkpoint", str(tmp_path / "nope")], "runs/e2", "evaluate")
    train = run_grid.Job("t", ["train", "--data", data], "checkpoints/t", "train")
    later = run_grid.Job("e3", ["evaluate", "--checkpoint", str(weights)], "runs/e3", "evaluate")
    todo = [collect, waiting, ready, train, later]
    assert run_grid.next_job(todo, tmp_path) is ready                       # needs no data: first
    (tmp_path / "runs" / "e1").mkdir(parents=True)
    (tmp_path / "runs" / "e1" / "results.json").write_text(json.dumps({"_checkpoint": {"progress": [1, 1]}}))
    assert run_grid.next_job(todo, tmp_path) is collect                     # e3 waits behind the training run
    (tmp_path / "checkpoints" / "t").mkdir(parents=True)
    (tmp_path / "checkpoints" / "t" / "last.json").write_text(json.dumps({"epoch": 30}))
    assert run_grid.next_job(todo, tmp_path) is waiting                     # no job needs the data any more


def an_evaluation(folder: Path, finished: list[str], driving: list[str]) -> None:
    """A run folder: records and traces of the `finished` routes, a flushed partial trace of the
    `driving` ones (no record yet)."""
    (folder / "records").mkdir(parents=True)
    (folder / "traces").mkdir()
    (folder / "run.json").write_text(json.dumps({"agent": "lightfuser"}))
    for key in finished:
        (folder / "records" / f"{key}.json").write_text(json.dumps({"route_id": key}))
        (folder / "traces" / f"{key}.npz").write_bytes(b"trace")
    for key in driving:
        (folder / "traces" / f"{key}.npz").write_bytes(b"partial")


def test_an_unfinished_evaluation_parks_its_finished_routes_and_the_next_machine_drives_the_rest(tmp_path):
    job = run_grid.Job("lightfuser_x", ["evaluate"], "runs/lightfuser_x", "evaluate")
    old, new, parked, runs = tmp_path / "old", tmp_path / "new", tmp_path / "parked", tmp_path / "runs_parked"
    an_evaluation(old / job.output, ["route_0_rep0", "route_1_rep0"], ["route_2_rep0"])
    (old / job.output / "records" / "route_3_rep0.json").write_text("{}")    # its trace not there: drives again
    (line,) = run_grid.park([job], old, parked, runs)
    assert line.startswith(f"lightfuser_x: 2 finished routes parked in {runs / 'lightfuser_x'}")
    kept = runs / job.name
    assert sorted(f.name for f in (kept / "records").iterdir()) == ["route_0_rep0.json", "route_1_rep0.json"]
    assert sorted(f.name for f in (kept / "traces").iterdir()) == ["route_0_rep0.npz", "route_1_rep0.npz"]
    assert run_grid.unpark(job, new, parked, runs)
    restored = new / job.output
    assert json.loads((restored / "run.json").read_text()) == {"agent": "lightfuser"}
    assert (restored / "traces" / "route_1_rep0.npz").read_bytes() == b"trace"
    (restored / "records" / "route_2_rep0.json").write_text("{}")       # this machine went on: never replaced
    assert not run_grid.unpark(job, new, parked, runs)
    assert (restored / "records" / "route_2_rep0.json").exists()


def test_a_collection_waits_behind_a_training_run_that_does_not_read_it(tmp_path):
    first, later = (str(tmp_path / "data" / name) for name in ("a", "b"))
    collect_b = run_grid.Job("b", ["collect", "--out", later], "data/b", "collect")
    own = run_grid.Job("t", ["train", "--data", first], "checkpoints/t", "train")     # reads a only
    reader = run_grid.Job("u", ["train", "--data", first, "--extra-data", later], "checkpoints/u", "train")
    todo = [collect_b, own, reader]
    assert run_grid.deferred(collect_b, todo[1:], tmp_path)
    assert run_grid.next_job(todo, tmp_path) is own                         # b is not collected before t
    (tmp_path / "checkpoints" / "t").mkdir(parents=True)
    (tmp_path / "checkpoints" / "t" / "last.json").write_text(json.dumps({"epoch": 30}))
    assert not run_grid.deferred(collect_b, todo[1:], tmp_path)
    assert run_grid.next_job(todo, tmp_path) is collect_b                   # its reader is next: collect it now


def test_the_pipeline_from_an_empty_folder_is_the_grids_recipe_and_reads_only_what_it_made(tmp_path, monkeypatch):
    shipped = tmp_path / "weights"                                          # committed weights of the same run names
    ship(shipped / "candidates", "teacher_lamps_s2", "checkpoints/teacher_lamps_s2")
    ship(shipped / "candidates", "student_lamps_curriculum_s2", "checkpoints/student_lamps_curriculum_s2")
    monkeypatch.setattr(run_grid, "committed_weights", functools.partial(run_grid.committed_weights, shipped=shipped))
    root = tmp_path / "root"
    collect, teacher, student = run_grid.pipeline(root, seed=2)
    assert not any(job.done(root) for job in (collect, teacher, student))   # committed copies do not skip a stage
    local_teacher = root / "checkpoints" / "teacher_lamps_s2" / "best.safetensors"
    assert student.argv[student.argv.index("--teacher") + 1] == str(local_teacher)   # nor become its teacher
    grid = {job.name: job for job in run_grid.jobs(root)}
    assert grid["teacher_lamps_s2"].done(root)                              # ... as they do in the grid
    assert grid["student_lamps_curriculum_s2"].argv[student.argv.index("--teacher") + 1] != str(local_teacher)
    assert teacher.argv == grid["teacher_lamps_s2"].argv                    # one home for the recipe
    assert [a for a in grid[run_grid.LAMPS_DATA].argv if a != "--view-shift"] == collect.argv
    (root / "checkpoints" / "teacher_lamps_s2").mkdir(parents=True)
    (root / "checkpoints" / "teacher_lamps_s2" / "last.json").write_text(json.dumps({"epoch": 30}))
    assert teacher.done(root) and not student.done(root)
