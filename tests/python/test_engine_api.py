"""The rest of the engine from a script: missions, evaluation, benchmark, trained policies, the store."""

import json
import subprocess

import numpy as np
import pytest

import seeker


def test_generated_missions_are_valid_and_repeatable(tmp_path):
    a = seeker.generate_mission(level=2, seed=42, targets=3)
    b = seeker.generate_mission(level=2, seed=42, targets=3)
    assert a.hash == b.hash and a.targets == 3
    assert seeker.validate(a) == []
    path = tmp_path / "m.json"
    a.save(path)
    assert seeker.load(path).hash == a.hash
    assert seeker.loads(a.to_json()).hash == a.hash


def test_evaluate_matches_the_cli(cli, scenarios):
    r = seeker.evaluate(scenarios / "search2.json", "belief-greedy", episodes=4, seed=3)
    assert r["planner"] == "belief-greedy" and r["episodes"] == 4
    per = r["per_episode"]
    assert list(per["seed"]) == [3, 4, 5, 6]
    assert per["steps"].dtype == np.float64 and per["found_all"].dtype == np.bool_
    run = subprocess.run([cli, "evaluate", str(scenarios / "search2.json"), "--planner", "belief-greedy",
                          "--episodes", "4", "--seed", "3", "--json", "--no-store"],
                         capture_output=True, text=True, check=True)
    j = json.loads(run.stdout)
    rows = j["episodes"]
    assert [row["steps"] for row in rows] == list(per["steps"])
    assert r["summary"]["steps"]["mean"] == pytest.approx(np.mean(per["steps"]))


def test_benchmark_rows_and_the_best(scenarios):
    t = seeker.benchmark(scenarios / "search1.json", ["lawnmower", "belief-greedy", "oracle"], episodes=3, seed=1)
    names = [row["planner"] for row in t["rows"]]
    assert names == ["lawnmower", "belief-greedy", "oracle"]
    assert t["best"] in ("lawnmower", "belief-greedy")
    for row in t["rows"]:
        assert row["steps_to_all"].shape == (3,)
        assert row["found_all_curve"].shape == (t["max_steps"] + 1,)
    with pytest.raises(ValueError, match="twice"):
        seeker.benchmark(scenarios / "search1.json", ["oracle", "oracle"], episodes=1)


def test_the_shipped_generalist_flies_from_python(scenarios):
    policy = scenarios.parent / "resources" / "policies" / "generalist.policy"
    env = seeker.SearchEnv(scenarios / "search1.json")
    p = seeker.load_policy(policy, env)
    obs, _ = env.reset(seed=1)
    while True:
        a = p.act(obs)
        assert a.dtype == np.float32 and env.action_space.contains(a)
        obs, r, terminated, truncated, info = env.step(a)
        if terminated or truncated:
            break
    assert info["metrics"]["success_rate"] > 0


def test_the_store_as_rows(cli, scenarios, tmp_path):
    db = tmp_path / "runs.db"
    subprocess.run([cli, "evaluate", str(scenarios / "search1.json"), "--planner", "lawnmower", "--episodes", "3",
                    "--seed", "2", "--db", str(db)], check=True, capture_output=True)
    with seeker.Store(db) as store:
        runs = store.runs()
        assert len(runs) == 1 and runs[0]["kind"] == "eval" and runs[0]["status"] == "completed"
        rid = runs[0]["id"]
        episodes = store.episodes(rid)
        assert [e["seed"] for e in episodes] == [2, 3, 4]
        assert all(e["planner"] == "lawnmower" and "steps" in e for e in episodes)
        assert store.scenario(rid).name == seeker.load(scenarios / "search1.json").name
        for key in store.series_keys(rid):
            s = store.series(rid, key)
            assert s["step"].dtype == np.int64 and s["value"].dtype == np.float64
        with pytest.raises(KeyError, match="no run 99"):
            store.episodes(99)
    with pytest.raises(seeker.SeekerError) as e:
        seeker.Store(tmp_path / "absent" / "x.db")
    assert e.value.kind == "not-found"
    # A file that is not a database: damaged, and the store's sentence names it.
    junk = tmp_path / "junk.db"
    junk.write_bytes(b"not a database" * 100)
    with pytest.raises(seeker.SeekerError, match="junk.db") as e:
        seeker.Store(junk)
    assert e.value.kind == "damaged"
