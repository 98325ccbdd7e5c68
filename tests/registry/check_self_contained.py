"""Checks that the two teachers added to prove the registry (ask-uncertain and its jointly
initiated variant) live only in their own files plus their registry lines: no build list,
CLI, loader or binding names them. Fails, naming the file, when any other source does.

    check_self_contained.py SOURCE_DIR
"""
import pathlib
import sys

OWN = {
    "src/ltt/teach/ask_uncertain.h",
    "src/ltt/teach/ask_uncertain.cc",
    "tests/registry/ask_uncertain_test.cc",
    "tests/registry/check_self_contained.py",
    "src/ltt/registry/registry.def",
}
NAMES = ("AskUncertain", "JointlyInitiated", "ask_uncertain")
SEARCHED = ("src", "apps", "python/src", "python/ltt", "tests", "cmake", "examples", "fuzz")
SUFFIXES = {".cc", ".h", ".def", ".py", ".txt", ".cmake"}


def main() -> int:
    root = pathlib.Path(sys.argv[1])
    files = [root / "CMakeLists.txt"]
    for folder in SEARCHED:
        files += [p for p in (root / folder).rglob("*") if p.suffix in SUFFIXES and p.is_file()]
    strays = []
    for path in files:
        relative = path.relative_to(root).as_posix()
        if relative in OWN:
            continue
        text = path.read_text(encoding="utf-8", errors="replace")
        strays += [f"{relative}: names {n}" for n in NAMES if n in text]
    with open(root / "src/ltt/registry/registry.def", encoding="utf-8") as f:
        lines = [line for line in f if line.startswith("LTT_TEACHER(")]
    for entry in ("AskUncertain", "JointlyInitiated"):
        count = sum(line.strip() == f"LTT_TEACHER({entry})" for line in lines)
        if count != 1:
            strays.append(f"registry.def: LTT_TEACHER({entry}) appears {count} times, not once")
    for stray in strays:
        print(stray)
    print(f"checked {len(files)} files: " + ("ok" if not strays else f"{len(strays)} strays"))
    return 1 if strays else 0


if __name__ == "__main__":
    sys.exit(main())
