"""Bad input raises clear exceptions with the engine's sentence, never a crash or a silent fix."""

import subprocess

import numpy as np
import pytest

import seeker


def test_wrong_action_shapes(scenarios):
    env = seeker.SearchEnv(scenarios / "search1.json")
    env.reset(seed=1)
    with pytest.raises(ValueError, match=r"shape \(2,\), not \(3,\)"):
        env.step(np.zeros(3, dtype=np.float32))
    with pytest.raises(ValueError, match=r"shape \(2,\), not \(1, 2\)"):
        env.step(np.zeros((1, 2)))
    with pytest.raises(ValueError, match="two numbers"):
        env.step("north")
    with pytest.raises(ValueError, match="not complex"):
        env.step(np.array([1 + 2j, 0]))
    env.step([0.1, 0.2])  # a list of two numbers is an action


def test_non_finite_actions(scenarios):
    env = seeker.SearchEnv(scenarios / "search1.json")
    env.reset(seed=1)
    with pytest.raises(ValueError, match=r"action\[0\] is NaN"):
        env.step(np.array([np.nan, 0.0]))
    with pytest.raises(ValueError, match=r"action\[1\] is infinite"):
        env.step(np.array([0.0, np.inf]))
    # The refused steps did not happen.
    _, _, _, _, info = env.step(np.zeros(2))
    assert info["t"] == 1


def test_step_before_reset(scenarios):
    env = seeker.SearchEnv(scenarios / "search1.json")
    with pytest.raises(ValueError, match="before reset"):
        env.step(np.zeros(2))


def test_a_missing_file(tmp_path):
    missing = tmp_path / "nowhere.json"
    with pytest.raises(FileNotFoundError) as e:
        seeker.SearchEnv(missing)
    assert e.value.filename == str(missing)
    assert str(missing) in str(e.value)


def test_an_invalid_file_names_line_and_field(tmp_path, scenarios, cli):
    text = (scenarios / "search1.json").read_text()
    bad = tmp_path / "bad.json"
    bad.write_text(text.replace('"max_steps": ', '"max_steps": -', 1))
    with pytest.raises(seeker.ScenarioError) as e:
        seeker.load(bad)
    assert isinstance(e.value, ValueError) and isinstance(e.value, seeker.SeekerError)
    assert e.value.kind == "bad-input"
    assert e.value.diagnostics and all(d.startswith(str(bad) + ":") for d in e.value.diagnostics)
    assert "max_steps" in str(e.value)
    # The same diagnostics as the CLI prints.
    run = subprocess.run([cli, "scenario", "validate", str(bad)], capture_output=True, text=True)
    assert run.returncode == 1
    cli_lines = [line for line in (run.stdout + run.stderr).splitlines() if ": error: " in line]
    assert seeker.validate(bad) == cli_lines == e.value.diagnostics
    assert seeker.validate(scenarios / "search1.json") == []


def test_not_json_and_wrong_types(tmp_path):
    junk = tmp_path / "junk.json"
    junk.write_bytes(b"\x00\x01 not json")
    with pytest.raises(seeker.ScenarioError):
        seeker.load(junk)
    with pytest.raises(seeker.ScenarioError, match="<string>"):
        seeker.loads("{")
    with pytest.raises(TypeError, match="seeker.Scenario"):
        seeker.SearchEnv(42)
    with pytest.raises(ValueError, match="unknown planner 'nope'"):
        seeker.evaluate(seeker.generate_mission(seed=3), "nope", episodes=1)
    with pytest.raises(ValueError, match="level must be 1..4"):
        seeker.generate_mission(level=9)
    with pytest.raises(ValueError, match="seed"):
        seeker.SearchEnv(seeker.generate_mission(seed=3), seed=-1)


def test_a_policy_that_is_not_one(tmp_path, scenarios):
    fake = tmp_path / "fake.policy"
    fake.write_bytes(b"not a policy at all" * 10)
    env = seeker.SearchEnv(scenarios / "search1.json")
    with pytest.raises(seeker.SeekerError, match=str(fake)) as e:
        seeker.load_policy(fake, env)
    assert e.value.kind == "bad-input"  # another kind of file, not a damaged policy
    with pytest.raises(seeker.SeekerError) as e:
        seeker.load_policy(tmp_path / "absent.policy", env)
    assert e.value.kind == "not-found"
    assert str(tmp_path / "absent.policy") in str(e.value)


def test_sizes_out_of_range(scenarios):
    with pytest.raises(ValueError, match="render_size"):
        seeker.SearchEnv(scenarios / "search1.json", render_mode="rgb_array", render_size=10**6)
    with pytest.raises(ValueError, match="num_envs"):
        seeker.VectorEnv(scenarios / "search1.json", 10**6)


def test_a_team_mission_is_refused_with_a_sentence(scenarios):
    # Gymnasium's API is one agent: a team of UAVs is flown by the CLI's team planners.
    with pytest.raises(Exception, match="is a team of 2 UAVs; this environment flies one UAV"):
        env = seeker.SearchEnv(scenarios / "field-team2.json")
        env.reset(seed=1)
