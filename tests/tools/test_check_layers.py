"""tools/check_layers.py on small trees of its own: a clean one passes, an upward include, a
folder missing from the list and a cycle between two files each fail with the place named."""
import os
import subprocess
import sys
import tempfile
import unittest

CHECKER = os.path.join(os.path.dirname(__file__), "..", "..", "tools", "check_layers.py")


def make_tree(root, files, layers=("core", "world", "env")):
    os.makedirs(os.path.join(root, "engine"))
    with open(os.path.join(root, "engine", "layers.txt"), "w") as f:
        f.write("# lowest first\n" + "\n".join(layers) + "\n")
    for rel, text in files.items():
        path = os.path.join(root, "engine", rel)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w") as f:
            f.write(text)


def run(root):
    p = subprocess.run([sys.executable, CHECKER, root], capture_output=True, text=True)
    return p.returncode, p.stdout


class CheckLayers(unittest.TestCase):
    def test_downward_includes_pass(self):
        with tempfile.TemporaryDirectory() as d:
            make_tree(d, {"core/a.h": "#pragma once\n", "world/w.h": '#include "core/a.h"\n',
                          "env/e.h": '#include "world/w.h"\n#include "core/a.h"\n#include <vector>\n',
                          "env/e.cpp": '#include "env/e.h"\n#include "generated.h"\n'})
            self.assertEqual(run(d), (0, ""))

    def test_upward_include_named(self):
        with tempfile.TemporaryDirectory() as d:
            make_tree(d, {"core/a.h": "#pragma once\n", "env/e.h": "#pragma once\n",
                          "world/w.cpp": '// x\n#include "env/e.h"\n'})
            rc, out = run(d)
            self.assertEqual(rc, 1)
            self.assertIn("engine/world/w.cpp:2: world/ includes env/e.h", out)

    def test_unlisted_folder_named(self):
        with tempfile.TemporaryDirectory() as d:
            make_tree(d, {"core/a.h": "", "extra/x.h": ""})
            rc, out = run(d)
            self.assertEqual(rc, 1)
            self.assertIn("folder 'extra' is not in engine/layers.txt", out)

    def test_cycle_within_a_folder_named(self):
        with tempfile.TemporaryDirectory() as d:
            make_tree(d, {"env/a.h": "", "env/a.cpp": '#include "env/b.h"\n',
                          "env/b.h": "", "env/b.cpp": '#include "env/c.h"\n',
                          "env/c.h": '#include "env/a.h"\n', "env/d.h": '#include "env/a.h"\n'})
            rc, out = run(d)
            self.assertEqual(rc, 1)
            self.assertIn("include cycle: env/a -> env/b -> env/c -> env/a", out)
            self.assertNotIn("env/d", out)

    def test_missing_list_is_status_2(self):
        with tempfile.TemporaryDirectory() as d:
            os.makedirs(os.path.join(d, "engine"))
            rc, _ = run(d)
            self.assertEqual(rc, 2)


if __name__ == "__main__":
    unittest.main()
