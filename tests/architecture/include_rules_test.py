"""Checks every #include under src/ and apps/ against the layer table of docs/architecture.md:
a file may include its own folder and the folders its row lists under "it may include", and
nothing else, so an include that runs up a layer (learn including registry), a library
including an application, or one domain including another fails, naming the file, the line
and the rule. The table is the rule: a row's first cell is a folder (`src/ltt/domains/*` is
any domain folder without a row of its own), its last cell the layers it may include, written
as folders without the `src/ltt/` prefix (`core`, `domains/pacman/engine`, `apps/report`;
`domains/*` is every domain folder, `src/ltt/*` every layer of the library). Includes that
are known to break the rules are listed, one a bullet, in the page's "Still to do" section
as "`FILE` includes `HEADER`"; they are accepted, and a listed one that is gone fails, so the
list cannot go stale.

    include_rules_test.py SOURCE_DIR     check the repository
    include_rules_test.py --self-test    check the checker on a made-up tree
"""
import pathlib
import re
import sys
import tempfile

PAGE = "docs/architecture.md"
SCANNED = ("src", "apps")
SUFFIXES = {".h", ".cc", ".def", ".inc"}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')
TICKED = re.compile(r"`([^`]+)`")
KNOWN = re.compile(r"^\s*[-*]\s+`([^`]+)`\s+includes\s+`([^`]+)`")


class Table:
    """The rows of the layer table: folder -> the layers it may include."""

    def __init__(self, page_text):
        self.rows = {}
        self.known = set()
        section = ""
        for line in page_text.splitlines():
            if line.startswith("#"):
                section = line.lstrip("#").strip().lower()
                continue
            if section == "the layers" and line.startswith("|"):
                cells = [c.strip() for c in line.strip().strip("|").split("|")]
                folders = TICKED.findall(cells[0]) if cells else []
                if len(cells) < 3 or not folders or not folders[0].startswith(("src/", "apps/")):
                    continue
                for folder in folders:
                    self.rows[folder.rstrip("/")] = TICKED.findall(cells[-1])
            elif section.startswith("still to do"):
                m = KNOWN.match(line)
                if m:
                    self.known.add((m.group(1), m.group(2)))
        if not self.rows:
            raise SystemExit(f"FAIL: {PAGE} has no layer table under '## The layers'")

    def layer(self, path):
        """The concrete layer of a repository path and its row, or (None, None)."""
        best = None
        for folder in self.rows:
            if folder.endswith("/*"):
                continue
            if path.startswith(folder + "/") and (best is None or len(folder) > len(best)):
                best = folder
        if best is not None:
            return short(best), best
        for folder in self.rows:
            if folder.endswith("/*") and path.startswith(folder[:-1]):
                rest = path[len(folder) - 1:].split("/")
                if len(rest) > 1:
                    return short(folder[:-1] + rest[0]), folder
        return None, None


def short(folder):
    return folder[len("src/ltt/"):] if folder.startswith("src/ltt/") else folder


def allowed(token, layer):
    if token == "src/ltt/*":
        return not layer.startswith("apps/")
    if token.endswith("/*"):
        return layer.startswith(token[:-1])
    return token == layer


def resolve(root, including, header):
    """The repository path an include names: the including file's folder, then src/ (ltt/...),
    then apps/, as the build's include path has them."""
    beside = (root / including).parent / header
    if beside.exists():
        return beside.resolve().relative_to(root.resolve()).as_posix()
    if header.startswith("ltt/"):
        return "src/" + header
    return "apps/" + header


def check(root):
    root = pathlib.Path(root)
    table = Table((root / PAGE).read_text())
    problems = []
    seen_known = set()
    files = 0
    for top in SCANNED:
        for path in sorted((root / top).rglob("*")):
            if path.suffix not in SUFFIXES or not path.is_file():
                continue
            files += 1
            relative = path.relative_to(root).as_posix()
            layer, row = table.layer(relative)
            if layer is None:
                problems.append(f"{relative}: its folder has no row in {PAGE}'s layer table")
                continue
            for number, line in enumerate(path.read_text(errors="replace").splitlines(), 1):
                m = INCLUDE.match(line)
                if not m:
                    continue
                target = resolve(root, relative, m.group(1))
                target_layer, _ = table.layer(target)
                if target_layer is None or target_layer == layer:
                    continue
                if any(allowed(t, target_layer) for t in table.rows[row]):
                    continue
                if (relative, m.group(1)) in table.known:
                    seen_known.add((relative, m.group(1)))
                    continue
                may = ", ".join(table.rows[row]) or "nothing of ltt"
                problems.append(f"{relative}:{number}: includes {m.group(1)} ({target_layer}); "
                                f"{layer} may include only {may} ({PAGE})")
    for file, header in sorted(table.known - seen_known):
        problems.append(f"{PAGE} lists '{file} includes {header}' as still to do, but that "
                        f"include is gone or allowed now: take it off the list")
    return files, problems


def self_test():
    page = """# Architecture
## The layers
| folder | what it owns | it may include |
|---|---|---|
| `src/ltt/core` | basics | nothing of ltt |
| `src/ltt/learn` | learners | `core` |
| `src/ltt/registry` | names | `core`, `learn`, `domains/*` |
| `src/ltt/domains/*` | a domain | `core`, `learn` |
| `apps/tool` | a program | `src/ltt/*` |
## Still to do
- `src/ltt/learn/b.cc` includes `ltt/domains/car/car.h`
- `src/ltt/learn/gone.cc` includes `ltt/registry/r.h`
"""
    files = {
        "src/ltt/core/a.h": "",
        "src/ltt/learn/a.h": '#include "ltt/core/a.h"\n',
        "src/ltt/learn/b.cc": '#include "ltt/domains/car/car.h"\n',
        "src/ltt/learn/up.cc": '#include <vector>\n#include "ltt/registry/r.h"\n',
        "src/ltt/registry/r.h": '#include "ltt/domains/car/car.h"\n#include "ltt/learn/a.h"\n',
        "src/ltt/domains/car/car.h": '#include "ltt/learn/a.h"\n#include "car_parts.h"\n',
        "src/ltt/domains/car/car_parts.h": "",
        "src/ltt/domains/boat/boat.h": '#include "ltt/domains/car/car.h"\n',
        "src/ltt/core/app.cc": '#include "tool/x.h"\n',
        "src/ltt/extra/e.h": "",
        "apps/tool/x.h": '#include "ltt/registry/r.h"\n#include "ltt/domains/car/car.h"\n',
    }
    expected = [
        "src/ltt/core/app.cc:1: includes tool/x.h (apps/tool)",
        "src/ltt/domains/boat/boat.h:1: includes ltt/domains/car/car.h (domains/car)",
        "src/ltt/extra/e.h: its folder has no row",
        "src/ltt/learn/up.cc:2: includes ltt/registry/r.h (registry)",
        "lists 'src/ltt/learn/gone.cc includes ltt/registry/r.h' as still to do",
    ]
    with tempfile.TemporaryDirectory() as tmp:
        root = pathlib.Path(tmp)
        (root / "docs").mkdir()
        (root / PAGE).write_text(page)
        for name, text in files.items():
            (root / name).parent.mkdir(parents=True, exist_ok=True)
            (root / name).write_text(text)
        _, problems = check(root)
    failures = [f"not reported: {e}" for e in expected if not any(e in p for p in problems)]
    failures += [f"reported wrongly: {p}" for p in problems
                 if not any(e in p for e in expected)]
    for f in failures:
        print("FAIL:", f)
    if not failures:
        print(f"ok: the checker reports the {len(expected)} planted problems and nothing else")
    return 1 if failures else 0


def main():
    if sys.argv[1:] == ["--self-test"]:
        return self_test()
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    files, problems = check(sys.argv[1])
    for p in problems:
        print("FAIL:", p)
    if not problems:
        print(f"ok: the includes of {files} files keep to {PAGE}'s layer table")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
