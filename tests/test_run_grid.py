"""The grid resumes across machines: committed weights count as a finished run, data is collected
again only for a job that still needs it."""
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


def test_the_grid_starts_with_the_shipped_pair_then_the_data_and_the_teacher_on_todays_world(tmp_path):
    grid = run_grid.jobs(tmp_path)
    names = [job.name for job in grid]
    shipped = [job for job in grid if "_shipped_" in job.name]
    assert names[:len(shipped)] == [job.name for job in shipped] and len(shipped) == 2 * len(run_grid.EVAL_SEEDS)
    assert not any("--contact-model" in job.argv for job in shipped)      # the world's default, as users run it
    collects = [job for job in grid if job.kind == "collect"]              # the frames train_lamps_s0 holds
    assert collects and all(job.argv[job.argv.index("--contact-model") + 1] == "pin" for job in collects)
    assert all("--checkpoint" not in job.argv for job in shipped)         # the shipped weights, as users run it
    assert names[len(shipped):len(shipped) + 2] == [run_grid.LAMPS_DATA, "teacher_lamps_s0"]
    assert len(names) == len(set(names))
    student = next(job for job in run_grid.jobs(tmp_path) if job.name == "student_lamps_curriculum_s0")
    teacher = student.argv[student.argv.index("--teacher") + 1]
    local = tmp_path / "checkpoints" / "teacher_lamps_s0" / "best.safetensors"
    assert teacher == str(run_grid.committed_weights("teacher_lamps_s0") or local)   # committed, else trained here
