"""tools/check_function_length.py on files of its own: short functions pass, a long one fails
with its place named, and braces in comments, strings, raw strings and characters, digit
separators, classes, namespaces and brace initialisers do not count as functions or lines."""
import os
import subprocess
import sys
import tempfile
import unittest

TOOLS = os.path.join(os.path.dirname(__file__), "..", "..", "tools")
CHECKER = os.path.join(TOOLS, "check_function_length.py")
sys.path.insert(0, TOOLS)
import check_function_length as cfl  # noqa: E402


def function(name, lines):
    return f"int {name}(int a) {{\n" + "    a += 1;\n" * (lines - 2) + "}\n"


def run(root, *folders):
    p = subprocess.run([sys.executable, CHECKER, root, *folders], capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


class CheckFunctionLength(unittest.TestCase):
    def test_the_limit_is_inclusive(self):
        self.assertEqual(cfl.long_functions(function("f", 80)), [])
        found = cfl.long_functions(function("f", 81))
        self.assertEqual([(first, lines) for first, lines, _ in found], [(1, 81)])

    def test_members_and_lambdas_are_measured_where_they_are(self):
        text = ("namespace a {\nnamespace {\nclass C {\npublic:\n    void m() {\n" + "        auto g = [] { return 1; };\n" * 90 +
                "    }\n    int n() const { return 2; }\n};\n}  // namespace\n}  // namespace a\n")
        found = cfl.long_functions(text)
        self.assertEqual([(first, lines) for first, lines, _ in found], [(5, 92)])
        self.assertIn("void m()", found[0][2])

    def test_braces_that_are_not_code_do_not_count(self):
        body = ('    const char* s = "}}}{";\n    char c = \'}\';\n    // } a comment\n    /* } and\n       { another */\n'
                '    auto r = R"x(}{"}")x";\n    long k = 1\'000\'000;\n')
        text = "int f() {\n" + body * 10 + "}\n" + function("g", 81)
        found = cfl.long_functions(text)
        self.assertEqual([(first, lines) for first, lines, _ in found], [(73, 81)])

    def test_tables_and_initialisers_are_not_functions(self):
        text = "const int kTable[] = {\n" + "    {1, 2},\n" * 100 + "};\nstruct S {\n" + "    int x = 0;\n" * 100 + "};\n"
        self.assertEqual(cfl.long_functions(text), [])

    def test_the_tree_run_names_file_and_line(self):
        with tempfile.TemporaryDirectory() as d:
            os.makedirs(os.path.join(d, "engine", "core"))
            with open(os.path.join(d, "engine", "core", "a.cpp"), "w") as f:
                f.write("// header\n" + function("short", 10) + function("tooLong", 100))
            rc, out, _ = run(d)
            self.assertEqual(rc, 1)
            self.assertEqual(len(out.splitlines()), 1)
            self.assertTrue(out.startswith(os.path.join("engine", "core", "a.cpp") + ":12: a function of 100 lines"), out)
            with open(os.path.join(d, "engine", "core", "a.cpp"), "w") as f:
                f.write(function("short", 10))
            self.assertEqual(run(d)[:2], (0, ""))

    def test_a_missing_tree_is_an_error_not_a_pass(self):
        with tempfile.TemporaryDirectory() as d:
            self.assertEqual(run(d)[0], 2)
            self.assertEqual(run(d, "nowhere")[0], 2)


if __name__ == "__main__":
    unittest.main()
