"""The DQN example runs: a PyTorch student advised by ltt's teachers, a few hundred steps."""

import importlib.util
import os
import pathlib

import pytest

torch = pytest.importorskip("torch", reason="python3-torch is not installed")


def load_example():
    path = pathlib.Path(os.environ["LTT_SOURCE_DIR"]) / "examples" / "dqn_student.py"
    spec = importlib.util.spec_from_file_location("dqn_student", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_smoke_run_trains_and_is_advised(tmp_path, capsys):
    example = load_example()
    out = tmp_path / "rows.json"
    rows = example.main(["--smoke", "--json", str(out)])
    by_teacher = {r["teacher"]: r for r in rows}
    assert set(by_teacher) == {"none", "early", "importance:t=200"}
    assert by_teacher["none"]["advice_used"] == 0
    # Early advising spends its budget from the first decision on
    assert by_teacher["early"]["advice_used"] > 0
    assert all(r["training_steps"] > 0 for r in rows)
    assert out.read_text().startswith("[")
    assert "| early | 1 |" in capsys.readouterr().out


def test_the_student_learns_from_replay():
    example = load_example()
    student = example.DQNStudent(warmup=8, batch=8, train_every=1)
    student.begin_trial(3)
    before = [p.detach().clone() for p in student.net.parameters()]
    import numpy as np
    rng = np.random.default_rng(0)
    obs = rng.random((3, 7))
    student.start_episode(obs, False)
    for step in range(20):
        nxt = rng.random((2, 7)) if step < 19 else None
        student.step(0, 10.0, nxt, False)
    after = list(student.net.parameters())
    assert student.updates > 0
    assert any(not torch.equal(b, a) for b, a in zip(before, after))


def test_same_seed_same_trial():
    example = load_example()
    first = example.main(["--smoke", "--teachers", "early"])
    second = example.main(["--smoke", "--teachers", "early"])
    assert [r["average_score"] for r in first] == [r["average_score"] for r in second]


def test_the_one_teacher_of_many_students_teaches_the_dqn_student(tmp_path):
    """scripts/otms_dqn.py reads the learned teacher out of a one-teacher-many-students store
    and advises the DQN student with it."""
    import subprocess
    import sys
    root = pathlib.Path(os.environ["LTT_SOURCE_DIR"])
    store = tmp_path / "otms.db"
    subprocess.run([os.environ["LTT_BINARY"], "run",
                    str(root / "experiments" / "one-teacher-many-students.toml"), "--scale",
                    "tiny", "--store", str(store), "-j", "1"], check=True, capture_output=True)
    script = str(root / "scripts" / "otms_dqn.py")
    done = subprocess.run([sys.executable, script, str(store), "--smoke"], check=True,
                          capture_output=True, text=True)
    side_by_side = subprocess.run([sys.executable, script, str(store), "--smoke", "--jobs", "2"],
                                  check=True, capture_output=True, text=True)
    assert side_by_side.stdout == done.stdout  # the same rows whatever the worker count
    learned = [line for line in done.stdout.splitlines()
               if line.startswith("| qteach-off (shared) |")]
    assert len(learned) == 1
    assert int(learned[0].rstrip(" |").split("|")[-1]) > 0  # it advised
    missing = subprocess.run([sys.executable, script, str(tmp_path / "none.db")],
                             capture_output=True, text=True)
    assert missing.returncode == 2 and "no such store" in missing.stderr
