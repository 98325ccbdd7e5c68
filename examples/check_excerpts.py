#!/usr/bin/env python3
"""Checks that every ```cpp excerpt of docs/extending.md is in one of the examples' files.

The examples are the source of truth: an excerpt must appear there as consecutive lines,
indentation aside (an excerpt from inside a function is shown unindented). Exits 1 naming
each excerpt that is found nowhere.

usage: check_excerpts.py DOC EXAMPLES_DIR
"""
import pathlib
import re
import sys


def lines_of(text):
    return [line.strip() for line in text.splitlines()]


def contains(haystack, needle):
    n = len(needle)
    return any(haystack[i:i + n] == needle for i in range(len(haystack) - n + 1))


def main():
    doc = pathlib.Path(sys.argv[1]).read_text()
    root = pathlib.Path(sys.argv[2])
    sources = [lines_of(p.read_text()) for p in sorted(root.rglob("*"))
               if p.suffix in (".h", ".cc")]
    excerpts = re.findall(r"```cpp\n(.*?)```", doc, re.S)
    missing = [e for e in excerpts if not any(contains(s, lines_of(e)) for s in sources)]
    for e in missing:
        print("not in the examples (update the excerpt or the example):\n" + e)
    print(f"{len(excerpts) - len(missing)} of {len(excerpts)} excerpts match the examples")
    return 1 if missing or not excerpts else 0


if __name__ == "__main__":
    sys.exit(main())
