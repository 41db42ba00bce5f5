"""tools/open_loop_headroom.py: the trails' copy keeps the targets' motion and flies to T, paths
fly at L a step, sightings are counted at the step positions, the local search never loses a
training trail it had, a flight lost after finding all counts as found (as in the benchmark), and a whole run through seeker-cli on a small generated mission (with
SEEKER_CLI set, as CTest sets it) reports figures that are fractions of its trails, its chosen
plan among them."""
import json
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np

TOOLS = os.path.join(os.path.dirname(__file__), "..", "..", "tools")
sys.path.insert(0, TOOLS)

import open_loop_headroom as olh  # noqa: E402


class Pieces(unittest.TestCase):
    def test_the_trails_copy_moves_the_same_targets_and_flies_to_the_end(self):
        s = {"name": "m", "sensing": {"fo_radius": 10.0, "detection": "probabilistic"},
             "uav": {"max_step": 5.0, "endurance": 900.0, "return": "launch"}, "targets": {"count": 3}}
        b = olh.trails_copy(s)
        self.assertNotIn("endurance", b["uav"])
        self.assertNotIn("return", b["uav"])
        self.assertEqual(b["targets"], s["targets"])
        self.assertEqual(b["sensing"], s["sensing"])
        self.assertIn("endurance", s["uav"])  # the mission itself is untouched

    def test_a_flight_that_ended_sooner_stays_where_it_ended(self):
        p = olh.padded([[0.0, 0.0], [1.0, 0.0]], 3)
        np.testing.assert_allclose(p, [[0, 0], [1, 0], [1, 0], [1, 0]])
        self.assertEqual(olh.padded([[0.0, 0.0]] * 6, 3).shape, (4, 2))

    def test_a_path_flies_at_most_a_step_apart_along_its_waypoints(self):
        p = olh.path_from_waypoints(np.array([0.0, 0.0]), np.array([[10.0, 0.0], [10.0, 7.0]]), 6, 5.0)
        self.assertEqual(p.shape, (7, 2))
        np.testing.assert_allclose(p[:5], [[0, 0], [5, 0], [10, 0], [10, 5], [10, 7]])
        np.testing.assert_allclose(p[5:], [[10, 7], [10, 7]])  # it stays at the last waypoint
        self.assertTrue((np.linalg.norm(np.diff(p, axis=0), axis=1) <= 5.0 + 1e-9).all())

    def test_sightings_count_the_leader_within_the_radius_at_a_step(self):
        path = np.array([[0.0, 0.0], [5.0, 0.0], [10.0, 0.0]])
        trails = np.array([
            [[20.0, 0.0], [14.0, 0.0], [30.0, 0.0]],   # within 10 of the UAV at step 1 only
            [[0.0, 10.0], [0.0, 30.0], [0.0, 40.0]],   # at exactly the radius at step 0
            [[50.0, 0.0], [50.0, 0.0], [50.0, 0.0]],   # never
        ])
        first = olh.first_sighting(path, trails, 10.0)
        self.assertEqual(first[0], 1)
        self.assertEqual(first[1], 0)
        self.assertEqual(first[2], np.iinfo(np.int64).max)
        self.assertAlmostEqual(olh.sighted(path, trails, 10.0), 2.0 / 3.0)

    def test_the_local_search_never_loses_a_training_trail(self):
        rng = np.random.default_rng(3)
        T = 30
        start = np.array([5.0, 5.0])
        # Trails drifting from random points of a 60 x 60 world.
        origins = rng.uniform(0, 60, (80, 1, 2))
        drift = rng.normal(0, 0.5, (80, 1, 2)) * np.arange(T + 1)[None, :, None]
        trails = origins + drift
        wp = np.tile(start, (T // 3, 1)) + 1.0
        before = olh.sighted(olh.path_from_waypoints(start, wp, T, 5.0), trails, 6.0)
        wp2, score = olh.optimise(start, wp, trails, T, 5.0, 6.0, (60.0, 60.0), 400, np.random.default_rng(1))
        self.assertGreaterEqual(score, before)
        self.assertAlmostEqual(score, olh.sighted(olh.path_from_waypoints(start, wp2, T, 5.0), trails, 6.0))
        self.assertGreater(score, before)  # a UAV hovering at its start sees almost none of them
        self.assertTrue(((wp2 >= 0) & (wp2 <= 60)).all())

    def test_found_all_is_the_benchmarks(self):
        eps = [{"metrics": {"episode_success": 1.0, "lost": 0.0}},
               {"metrics": {"episode_success": 1.0, "lost": 1.0}},   # found all, then not home in time
               {"metrics": {"episode_success": 0.5, "lost": 0.0}},
               {"metrics": {"episode_success": 1.0}}]                # a mission without a return
        self.assertAlmostEqual(olh.found_all(eps), 0.75)
        self.assertEqual(olh.found_all([]), 0.0)

    def test_leader_trails_keep_only_whole_episodes(self):
        eps = [{"targets": [[[float(t), 0.0], [0.0, 0.0]] for t in range(6)]},
               {"targets": [[[1.0, 1.0]] for _ in range(3)]}]
        tr = olh.leader_trails(eps, 5)
        self.assertEqual(tr.shape, (1, 6, 2))
        np.testing.assert_allclose(tr[0, :, 0], range(6))


@unittest.skipUnless(os.environ.get("SEEKER_CLI"), "needs SEEKER_CLI (set by CTest)")
class WholeRun(unittest.TestCase):
    def test_a_small_mission(self):
        cli = os.environ["SEEKER_CLI"]
        with tempfile.TemporaryDirectory() as tmp:
            m = os.path.join(tmp, "m.json")
            subprocess.run([cli, "scenario", "generate", "--mission", "--level", "1", "--seed", "7", "-o", m],
                           check=True, stdout=subprocess.DEVNULL)
            out = subprocess.run([sys.executable, os.path.join(TOOLS, "open_loop_headroom.py"), m, "--cli", cli,
                                  "--planner", "belief-greedy", "--trails", "40", "--planner-episodes", "4",
                                  "--iterations", "50", "--json"], check=True, capture_output=True, text=True).stdout
        r = json.loads(out)
        self.assertEqual(r["trails"], 40)
        self.assertEqual(r["episodes"], 4)
        self.assertEqual(len(r["plans_test"]), 4)
        for k in ("found_all", "plans_test_mean", "chosen_train", "chosen_test", "optimised_train", "optimised_test"):
            self.assertTrue(0.0 <= r[k] <= 1.0, r)
        self.assertAlmostEqual(r["plans_test_mean"], sum(r["plans_test"]) / 4)
        self.assertEqual(r["chosen_test"], r["plans_test"][r["chosen"]])
        self.assertGreaterEqual(r["optimised_train"], r["chosen_train"])

if __name__ == "__main__":
    unittest.main()
