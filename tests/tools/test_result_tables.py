"""tools/field_results.py's pooling, which tools/planner_choice.py and tools/learned_proof.py
share, on small benchmark tables of its own: the steps read back from a found-all curve, found-all
and the median pooled over tables, a scenario's seed ranges flown apart merged as one, and the
planner-choice file's figures."""
import json
import os
import subprocess
import sys
import tempfile
import unittest

TOOLS = os.path.join(os.path.dirname(__file__), "..", "..", "tools")
sys.path.insert(0, TOOLS)

import field_results  # noqa: E402
import learned_proof  # noqa: E402


def row(planner, steps, T, hits=0.0, ms=1.0, score=0.5):
    """A benchmark row whose episodes took `steps` (T or more: not all found)."""
    n = len(steps)
    curve = [100.0 * sum(1 for s in steps if s <= t) / n for t in range(T + 1)]
    found = sum(1 for s in steps if s < T) * 100.0 / n
    return {"planner": planner, "episodes": n, "found_all_percent": found, "found_all_curve": curve, "hits_per_episode": hits,
            "decision_ms_per_step": ms, "discounted_score": score}


def table(scenario, seed, T, rows):
    return {"scenario": scenario, "seed": seed, "episodes": rows[0]["episodes"], "max_steps": T, "rows": rows}


class Pooling(unittest.TestCase):
    def test_steps_come_back_from_the_curve(self):
        r = row("a", [3, 5, 5, 9, 20], 20)
        self.assertEqual(field_results.steps_of(r, 20), [3, 5, 5, 9, 20])

    def test_pooled_over_tables(self):
        t1 = table("m1", 1, 20, [row("a", [2, 4, 20], 20), row("b", [3, 3, 3], 20)])
        t2 = table("m2", 1, 10, [row("a", [6], 10, hits=1.0), row("b", [10], 10)])
        pools = field_results.pool_tables([t1, t2])
        self.assertEqual(list(pools), ["a", "b"])
        self.assertEqual(pools["a"].episodes, 4)
        self.assertAlmostEqual(pools["a"].found_all(), 75.0)
        self.assertEqual(pools["a"].median_steps(), 5.0)  # 2, 4, 6, 20
        self.assertAlmostEqual(pools["a"].hits, 1.0)
        self.assertAlmostEqual(pools["b"].found_all(), 75.0)
        self.assertEqual(pools["b"].median_steps(), 3.0)

    def test_seed_ranges_flown_apart_merge_as_one(self):
        whole = table("m", 100, 20, [row("a", [2, 4, 20, 7], 20)])
        first = table("m", 100, 20, [row("a", [2, 4], 20)])
        second = table("m", 102, 20, [row("a", [20, 7], 20)])
        with tempfile.TemporaryDirectory() as d:
            paths = []
            for k, t in enumerate((whole, first, second)):
                paths.append(os.path.join(d, f"{k}.json"))
                with open(paths[-1], "w") as f:
                    json.dump([t], f)
            one = learned_proof.merged(paths[:1])["m"]
            two = learned_proof.merged(paths[1:])["m"]
        self.assertEqual(one["rows"]["a"].steps, [2, 4, 7, 20])
        self.assertEqual(sorted(two["rows"]["a"].steps), one["rows"]["a"].steps)
        self.assertEqual(two["rows"]["a"].found_all(), one["rows"]["a"].found_all())
        self.assertEqual(learned_proof.seeds_of(two), "4 seeds from 100")
        self.assertEqual(learned_proof.seeds_of({"seeds": [(100, 2), (105, 2)]}), "4 seeds")

    def test_planner_choice_file(self):
        t = table("m", 1, 20, [row("a", [2, 4, 20], 20, score=0.2), row("b", [3, 3, 3], 20, score=0.8)])
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "t.json")
            with open(path, "w") as f:
                json.dump([t], f)
            out = subprocess.run([sys.executable, os.path.join(TOOLS, "planner_choice.py"), "--source", "here", "--field", path],
                                 capture_output=True, text=True, check=True).stdout
        scales = json.loads(out)["scales"]
        self.assertEqual(list(scales), ["field"])
        self.assertEqual(scales["field"], [{"planner": "a", "episodes": 3, "found_all": 66.7, "median_steps": 4, "score": 0.2},
                                           {"planner": "b", "episodes": 3, "found_all": 100.0, "median_steps": 3, "score": 0.8}])

    def test_a_file_that_is_no_table_is_named(self):
        with tempfile.TemporaryDirectory() as d:
            cases = {"empty.json": ("", "empty"), "half.json": ('[{"rows": [', "not JSON"),
                     "other.json": ('{"format": "seeker-planner-choice"}', "no rows and max_steps")}
            for name, (text, why) in cases.items():
                path = os.path.join(d, name)
                with open(path, "w") as f:
                    f.write(text)
                with self.assertRaises(SystemExit) as e:
                    field_results.read_tables(path)
                self.assertIn(path, str(e.exception.code))
                self.assertIn(why, str(e.exception.code))
            with self.assertRaises(SystemExit) as e:
                field_results.read_tables(os.path.join(d, "missing.json"))
            self.assertIn("cannot be read", str(e.exception.code))


if __name__ == "__main__":
    unittest.main()
