"""The example keeps working: a few thousand steps of DAgger from Python, then the table."""

import os
import subprocess
import sys



def test_train_vector_example_runs(scenarios):
    import torch  # noqa: F401  (python3-torch: tools/dev.sh installs it)
    example = scenarios.parent / "examples" / "train_vector.py"
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1")
    run = subprocess.run([sys.executable, str(example), "--steps", "1600", "--envs", "4", "--rounds", "2", "--episodes", "2"],
                         capture_output=True, text=True, env=env, timeout=600)
    assert run.returncode == 0, run.stderr
    assert "round 2/2" in run.stdout
    lines = [line for line in run.stdout.splitlines() if line.startswith("search")]
    assert len(lines) == 15 and sum("python student" in line for line in lines) == 3
