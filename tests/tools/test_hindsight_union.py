"""tools/hindsight_union.py on evaluate files of its own: each planner's found-all, the unions of
the first k planners, the failures two planners share, lost flights counted as found as the
benchmark counts them, units
missing a planner left out, and files of different episode counts refused."""
import io
import json
import os
import sys
import tempfile
import unittest
from contextlib import redirect_stderr, redirect_stdout

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "tools"))

import hindsight_union as hu  # noqa: E402


def write(folder, unit, planner, outcomes):
    """outcomes: per episode 1 (found all), 0 (not), or "lost" (found all, then lost)."""
    eps = [{"episode": i, "episode_success": 0.0 if o == 0 else 1.0, "lost": 1.0 if o == "lost" else 0.0} for i, o in enumerate(outcomes)]
    with open(os.path.join(folder, f"{unit}-{planner}.json"), "w") as f:
        json.dump({"episodes": eps}, f)


class HindsightUnion(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.d = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def table(self, planners):
        out = io.StringIO()
        with redirect_stdout(out):
            self.assertEqual(hu.main(["table", self.d, "--planners", ",".join(planners), "--json"]), 0)
        return json.loads(out.getvalue())

    def test_unions_and_shared_failures(self):
        write(self.d, "field1", "a", [1, 0, 0, 1])
        write(self.d, "field1", "b", [0, 1, 0, 1])
        write(self.d, "field1", "c", [0, 0, 1, 0])
        write(self.d, "rs0", "a", [0])
        write(self.d, "rs0", "b", ["lost"])
        write(self.d, "rs0", "c", [1])
        r = self.table(["a", "b", "c"])
        self.assertEqual(r["units"], 2)
        pool = r["groups"]["pool"]
        self.assertAlmostEqual(pool["single"]["a"]["found_all_percent"], 40.0)
        self.assertAlmostEqual(pool["single"]["b"]["found_all_percent"], 60.0)  # the lost flight found all
        self.assertEqual([u["missed"] for u in pool["unions"]], [1, 0])  # a or b: field1's episode 2
        self.assertEqual(r["groups"]["nine maps"]["unions"][0]["missed"], 1)
        self.assertEqual(r["groups"]["random missions"]["unions"][1]["missed"], 0)
        ab = next(s for s in r["shared"] if s["planner"] == "a" and s["also"] == "b")
        self.assertEqual((ab["failures"], ab["shared"]), (3, 1))
        ca = next(s for s in r["shared"] if s["planner"] == "c" and s["also"] == "a")
        self.assertEqual((ca["failures"], ca["shared"]), (3, 1))

    def test_a_unit_without_every_planner_is_left_out(self):
        write(self.d, "field1", "a", [1])
        write(self.d, "field1", "b", [0])
        write(self.d, "field2", "a", [1, 1])
        r = self.table(["a", "b"])
        self.assertEqual(r["units"], 1)
        self.assertEqual(r["groups"]["pool"]["single"]["a"]["episodes"], 1)

    def test_different_episode_counts_are_refused(self):
        write(self.d, "field1", "a", [1, 0])
        write(self.d, "field1", "b", [1])
        with self.assertRaises(SystemExit) as e:
            hu.main(["table", self.d, "--planners", "a,b"])
        self.assertIn("different episode counts", str(e.exception.code))

    def test_an_empty_folder_says_to_fly_first(self):
        with self.assertRaises(SystemExit) as e:
            hu.main(["table", self.d])
        self.assertIn("fly first", str(e.exception.code))

    def test_fly_runs_every_unit_once_and_resumes(self):
        # A stand-in for seeker-cli: generate writes a mission, evaluate an episode per --episodes
        # (belief-greedy finds all, every other planner nothing), and every call is logged.
        log = os.path.join(self.d, "calls")
        cli = os.path.join(self.d, "cli")
        with open(cli, "w") as f:
            f.write(f"""#!{sys.executable}
import json, sys
a = sys.argv[1:]
open({log!r}, "a").write(" ".join(a[:2]) + "\\n")
if a[0] == "scenario":
    open(a[a.index("-o") + 1], "w").write("{{}}")
else:
    n = int(a[a.index("--episodes") + 1])
    ok = 1.0 if a[a.index("--planner") + 1] == "belief-greedy" else 0.0
    print(json.dumps({{"episodes": [{{"episode_success": ok, "lost": 0.0}}] * n}}))
""")
        os.chmod(cli, 0o755)
        args = ["fly", self.d, "--cli", cli, "--maps", "field1", "--missions", "2", "--planners", "belief-greedy,lawnmower"]
        self.assertEqual(hu.main(args), 0)
        calls = open(log).read().split("\n")
        self.assertEqual(sum(c.startswith("evaluate") for c in calls), 6)  # 3 units x 2 planners
        self.assertEqual(sum(c.startswith("scenario") for c in calls), 2)
        self.assertEqual(hu.main(args), 0)  # nothing flown again
        self.assertEqual(open(log).read().count("evaluate"), 6)
        out = io.StringIO()
        with redirect_stdout(out):
            hu.main(["table", self.d, "--maps", "field1", "--missions", "2", "--planners", "belief-greedy,lawnmower", "--json"])
        r = json.loads(out.getvalue())
        self.assertEqual(r["groups"]["pool"]["single"]["belief-greedy"], {"episodes": 202, "found_all_percent": 100.0})
        self.assertEqual(r["groups"]["pool"]["single"]["lawnmower"]["found_all_percent"], 0.0)

    def test_a_failing_flight_is_reported_and_not_kept(self):
        cli = os.path.join(self.d, "cli")
        with open(cli, "w") as f:
            f.write(f"#!{sys.executable}\nimport sys\nif sys.argv[1] == 'scenario': open(sys.argv[-1], 'w').write('{{}}')\n"
                    "else: sys.stderr.write('bad mission\\n'); sys.exit(2)\n")
        os.chmod(cli, 0o755)
        err = io.StringIO()
        with redirect_stderr(err):
            rc = hu.main(["fly", self.d, "--cli", cli, "--maps", "", "--missions", "1", "--planners", "lawnmower", "--jobs", "1"])
        self.assertEqual(rc, 1)
        self.assertIn("bad mission", err.getvalue())
        self.assertFalse(os.path.exists(os.path.join(self.d, "rs0-lawnmower.json")))

    def test_the_units_are_the_proofs(self):
        names = [u[0] for u in hu.units()]
        self.assertEqual(len(names), 9 + 200)
        self.assertEqual(sum(u[2] for u in hu.units()), 2000)


if __name__ == "__main__":
    unittest.main()
