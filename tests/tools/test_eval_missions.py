"""tools/eval-missions.sh, the one rule for the proofs' random evaluation missions: mission k from
seed 1 000 000 + k at clutter level 1 + k mod 4, the field family or 3-target classic missions,
extra arguments passed on, files already there kept, a failed draw reported with its mission and
leaving no file; with SEEKER_CLI set (as CTest sets it) the real generator writes valid missions."""
import json
import os
import subprocess
import sys
import tempfile
import unittest

SCRIPT = os.path.join(os.path.dirname(__file__), "..", "..", "tools", "eval-missions.sh")


def run(*args):
    return subprocess.run(["bash", SCRIPT, *args], capture_output=True, text=True)


class EvalMissions(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.d = self.tmp.name
        self.log = os.path.join(self.d, "calls")
        self.cli = os.path.join(self.d, "cli")
        with open(self.cli, "w") as f:  # logs its arguments; seed 1000003 fails
            f.write(f"""#!{sys.executable}
import sys
a = sys.argv[1:]
open({self.log!r}, "a").write(" ".join(a) + "\\n")
if "1000003" in a:
    sys.exit(3)
open(a[a.index("-o") + 1], "w").write("{{}}")
""")
        os.chmod(self.cli, 0o755)

    def tearDown(self):
        self.tmp.cleanup()

    def calls(self):
        return [c.split() for c in open(self.log).read().splitlines()]

    def test_seeds_levels_families_and_passed_arguments(self):
        out = os.path.join(self.d, "rs")
        self.assertEqual(run("field", out, "0", "3", self.cli, "--uavs", "2").returncode, 0)
        self.assertEqual(sorted(os.listdir(out)), ["m0.json", "m1.json", "m2.json"])
        for k, c in enumerate(self.calls()):
            self.assertEqual(c[:3], ["scenario", "generate", "--mission"])
            self.assertEqual(c[c.index("--seed") + 1], str(1000000 + k))
            self.assertEqual(c[c.index("--level") + 1], str(1 + k % 4))
            self.assertEqual(c[c.index("--family") + 1], "field")
            self.assertEqual(c[c.index("--uavs") + 1], "2")
            self.assertNotIn("--targets", c)
        os.remove(self.log)
        self.assertEqual(run("classic", os.path.join(self.d, "cl"), "5", "2", self.cli).returncode, 0)
        c = self.calls()
        self.assertEqual([x[x.index("--seed") + 1] for x in c], ["1000005", "1000006"])
        self.assertEqual([x[x.index("--level") + 1] for x in c], ["2", "3"])
        self.assertTrue(all(x[x.index("--targets") + 1] == "3" and "--family" not in x for x in c))

    def test_missions_there_are_kept_and_a_failure_says_which(self):
        out = os.path.join(self.d, "rs")
        os.makedirs(out)
        with open(os.path.join(out, "m1.json"), "w") as f:
            f.write("kept")
        r = run("field", out, "0", "5", self.cli)
        self.assertEqual(r.returncode, 1)
        self.assertIn("mission 3 (seed 1000003)", r.stderr)
        self.assertEqual(open(os.path.join(out, "m1.json")).read(), "kept")
        self.assertEqual(sorted(os.listdir(out)), ["m0.json", "m1.json", "m2.json"])  # no part file of 3
        self.assertEqual([c[c.index("--seed") + 1] for c in self.calls()], ["1000000", "1000002", "1000003"])

    def test_bad_arguments_are_refused(self):
        self.assertEqual(run("field", self.d).returncode, 2)
        r = run("team", self.d, "0", "1", self.cli)
        self.assertEqual(r.returncode, 2)
        self.assertIn("unknown family", r.stderr)
        self.assertEqual(run("field", self.d, "-1", "1", self.cli).returncode, 2)
        self.assertFalse(os.path.exists(self.log))

    @unittest.skipUnless(os.environ.get("SEEKER_CLI"), "SEEKER_CLI not set")
    def test_the_real_generator_writes_valid_missions(self):
        cli = os.environ["SEEKER_CLI"]
        out = os.path.join(self.d, "real")
        self.assertEqual(run("classic", out, "0", "2", cli).returncode, 0)
        for k in range(2):
            p = os.path.join(out, f"m{k}.json")
            self.assertEqual(subprocess.run([cli, "scenario", "validate", p], capture_output=True).returncode, 0)
            m = json.load(open(p))
            self.assertEqual(m["targets"]["count"], 3)
            self.assertEqual(m["name"], f"mission-level{1 + k}-seed{1000000 + k}")
            self.assertEqual(m["world"]["width"], 55.0)


if __name__ == "__main__":
    unittest.main()
