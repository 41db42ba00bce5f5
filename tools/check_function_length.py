#!/usr/bin/env python3
"""Checks that no C++ function of the product is longer than a screen (docs/style.md: a function
longer than about 80 lines is several functions).

Reads every .h and .cpp under the folders given (by default engine, ui, app, python and bench of
the tree named), with comments and string literals blanked out so that their braces do not count.
A function is a brace block opened at namespace or class scope after a parameter list (lambdas
within it count as its own lines); its length runs from the line of its opening brace to that of
its closing one. Exit status 0 when all hold, 1 with one line per function too long
(FILE:LINE: message), 2 when the tree cannot be read.
"""
import os
import re
import sys

LIMIT = 80
FOLDERS = ("engine", "ui", "app", "python", "bench")


def blank(text):
    """The text with comments and string and character literals emptied, its lines kept."""
    keep = lambda m: '""' + "\n" * m.group(0).count("\n")
    text = re.sub(r'R"([^(\s]*)\((.*?)\)\1"', keep, text, flags=re.S)
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            i = n if j < 0 else j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append("\n" * text.count("\n", i, j))
            i = j
        elif c == "'" and i > 0 and text[i - 1].isalnum():  # a digit separator: 1'000'000
            out.append(c)
            i += 1
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            out.append(c + c)
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def long_functions(text, limit=LIMIT):
    """(first line, lines, what precedes the brace) of each function longer than limit lines."""
    text = blank(text)
    found, stack, line = [], [], 1
    last = 0  # where the text since the last ; { or } begins
    for i, c in enumerate(text):
        if c == "\n":
            line += 1
        elif c == "{":
            head = text[last:i]
            outer = all(kind in ("namespace", "class") for kind, _, _ in stack)
            if re.search(r"\bnamespace\b", head) or re.search(r'\bextern\s*""', head):
                kind = "namespace"
            elif re.search(r"\b(class|struct|union|enum)\b[^()]*$", head):
                kind = "class"
            elif outer and ")" in head:
                kind = "function"
            else:
                kind = "block"
            stack.append((kind, line, " ".join(head.split())))
            last = i + 1
        elif c == "}":
            if stack:
                kind, first, head = stack.pop()
                if kind == "function" and line - first + 1 > limit:
                    found.append((first, line - first + 1, head))
            last = i + 1
        elif c == ";":
            last = i + 1
    return found


def main(argv):
    root = argv[1] if len(argv) > 1 else "."
    folders = argv[2:] or [f for f in FOLDERS if os.path.isdir(os.path.join(root, f))]
    if not folders:
        print(f"{root}: none of {', '.join(FOLDERS)} is there", file=sys.stderr)
        return 2
    problems = 0
    for folder in folders:
        base = os.path.join(root, folder)
        if not os.path.isdir(base):
            print(f"{base}: not a folder", file=sys.stderr)
            return 2
        for where, _, files in sorted(os.walk(base)):
            for name in sorted(files):
                if not name.endswith((".h", ".cpp")):
                    continue
                path = os.path.join(where, name)
                try:
                    with open(path, encoding="utf-8", errors="replace") as f:
                        text = f.read()
                except OSError as e:
                    print(f"{path}: cannot be read: {e.strerror}", file=sys.stderr)
                    return 2
                for first, lines, head in long_functions(text):
                    rel = os.path.relpath(path, root)
                    print(f"{rel}:{first}: a function of {lines} lines, more than {LIMIT}: "
                          f"'{head[:70]}' (split it into named steps)")
                    problems += 1
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
