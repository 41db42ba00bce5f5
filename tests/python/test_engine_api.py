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


def test_the_learned_planners_by_name_as_the_cli_flies_them(cli, scenarios, tmp_path):
    names = seeker.planner_names()
    assert names[-2:] == ["generalist", "generalist-lookahead"]
    policy = scenarios.parent / "resources" / "policies" / "generalist.policy"
    # The guided search from Python flies the episodes `seeker-cli evaluate` flies, the shipped file
    # by default and a file named by generalist= (here a copy of it) alike.
    copy = tmp_path / "mine.policy"
    copy.write_bytes(policy.read_bytes())
    r = seeker.evaluate(scenarios / "search2.json", "generalist-lookahead", episodes=3, seed=5)
    mine = seeker.evaluate(scenarios / "search2.json", "generalist-lookahead", episodes=3, seed=5, generalist=copy)
    run = subprocess.run([cli, "evaluate", str(scenarios / "search2.json"), "--planner", "generalist-lookahead",
                          "--generalist", str(copy), "--episodes", "3", "--seed", "5", "--json", "--no-store"],
                         capture_output=True, text=True, check=True)
    steps = [row["steps"] for row in json.loads(run.stdout)["episodes"]]
    assert list(r["per_episode"]["steps"]) == steps == list(mine["per_episode"]["steps"])
    t = seeker.benchmark(scenarios / "search1.json", ["belief-greedy", "generalist"], episodes=2, generalist=copy)
    assert [row["planner"] for row in t["rows"]] == ["belief-greedy", "generalist"]
    env = seeker.SearchEnv(scenarios / "search1.json")
    p = env.planner("generalist", generalist=copy)
    obs, _ = env.reset(seed=1)
    assert env.action_space.contains(p.act(obs))
    # A file where no learned planner flies, a damaged file and a device are refused with a sentence.
    with pytest.raises(ValueError, match="flown by the learned planners"):
        seeker.evaluate(scenarios / "search1.json", "belief-greedy", episodes=1, generalist=copy)
    with pytest.raises(ValueError, match="flown by the learned planners"):
        env.planner("lawnmower", generalist=copy)
    bad = tmp_path / "bad.policy"
    bad.write_bytes(policy.read_bytes()[:4000])
    with pytest.raises(seeker.SeekerError, match="bad.policy"):
        seeker.evaluate(scenarios / "search1.json", "generalist", episodes=1, generalist=bad)
    with pytest.raises(seeker.SeekerError, match="is a device"):
        env.planner("generalist-lookahead", generalist="/dev/zero")


def test_the_recommended_planner_is_the_clis(cli, scenarios):
    for name in ("search1.json", "field1.json"):
        c = seeker.recommended_planner(scenarios / name)
        assert c["planner"] in seeker.planner_names()
        assert c["scale"] == ("classic" if name.startswith("search") else "field")
        assert 0 < c["figures"]["found_all_percent"] <= 100 and c["figures"]["episodes"] > 0
        assert c["planner"] in c["why"] and c["source"]
        run = subprocess.run([cli, "scenario", "info", str(scenarios / name)], capture_output=True, text=True, check=True)
        assert c["why"].split(":")[0] in run.stdout  # the same choice, in the same words
    with pytest.raises(TypeError):
        seeker.recommended_planner(42)  # not a mission


def test_a_team_mission_is_flown_by_the_team_planners_as_the_cli_flies_it(cli, scenarios):
    team = scenarios / "field-team2.json"
    r = seeker.evaluate(team, "belief-greedy", episodes=2, seed=1)
    run = subprocess.run([cli, "evaluate", str(team), "--planner", "belief-greedy", "--episodes", "2", "--seed", "1",
                          "--json", "--no-store"], capture_output=True, text=True, check=True)
    assert list(r["per_episode"]["steps"]) == [row["steps"] for row in json.loads(run.stdout)["episodes"]]
    t = seeker.benchmark(team, ["lawnmower", "belief-greedy"], episodes=2, seed=1)
    assert t["uavs"] == 2 and t["team_bound"].shape == (2,)
    assert all(row["median_ratio_to_bound"] >= 1.0 for row in t["rows"])
    with pytest.raises(seeker.SeekerError, match="lower bound"):
        seeker.evaluate(team, "oracle", episodes=1)  # one UAV's planner: the team has its bound instead
    with pytest.raises(ValueError, match="team mission"):
        seeker.evaluate(team, scenarios.parent / "resources" / "policies" / "generalist.policy", episodes=1)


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
