"""Checks that the advice budget's default and each learner hyperparameter's name are written
once: the budget's 1000 only as kDefaultBudget (src/ltt/teach/teaching_defaults.h), and the
names alpha, epsilon, gamma, lambda and beta as quoted keys only in the learner parameter
schema (src/ltt/learn/learner_param_schema.cc). Every other place reads them from there.
Fails, naming the file and line, when a source writes one again.

    check_written_once.py SOURCE_DIR
"""
import pathlib
import re
import sys

SEARCHED = ("src", "apps", "python/src", "python/ltt", "examples")
SUFFIXES = {".cc", ".h", ".py", ".pyi"}

BUDGET = re.compile(r"\w*budget\b\"?\s*(?::\s*int\s*)?[=,]\s*1000\b", re.IGNORECASE)
BUDGET_HOME = {"src/ltt/teach/teaching_defaults.h": 1}
# the paper's B, which a report compares a stored experiment's budgets with: a fact about the
# paper, not a default
BUDGET_ELSEWHERE = {"apps/report/report_common.cc": 1}

NAMES = re.compile(r"\"(alpha|epsilon|gamma|lambda|beta)\"")
NAMES_HOME = {"src/ltt/learn/learner_param_schema.cc": 5}
# Quoted uses that are not a learner's hyperparameter, or readers being rewritten at the
# same time that are still to move onto the schema; each with the count it has today, so a
# new one fails here.
NAMES_ELSEWHERE = {
    # a statistical test's significance level
    "src/ltt/stats/multiple_comparisons.cc": 1,
    "src/ltt/analysis/store_stats_json.cc": 1,
    # a Python student's own exploration argument and property
    "python/src/bind_learning.cc": 2,
    # the policy and teacher file formats' keys (a reader's and a writer's table each): the
    # vocabulary of files already stored, fixed by the format whatever the schema calls a
    # parameter; the files' round-trip tests hold them to it
    "src/ltt/learn/policy_file.cc": 10,
    "src/ltt/teach/teacher_file.cc": 8,
    # the acting record's stored key: a store's format, which must not follow a rename in the
    # schema, or older stores would stop reading back
    "src/ltt/store/summaries.cc": 1,
    # the schema's header, in a comment showing a key
    "src/ltt/learn/learner_param_schema.h": 1,
}


def count(files, pattern):
    found = {}
    for path, relative in files:
        for number, line in enumerate(path.read_text(encoding="utf-8", errors="replace").splitlines(), 1):
            hits = len(pattern.findall(line))
            if hits:
                found.setdefault(relative, []).append((number, line.strip(), hits))
    return found


def check(what, found, home, elsewhere):
    problems = []
    allowed = {**home, **elsewhere}
    for relative, hits in sorted(found.items()):
        total = sum(h for _, _, h in hits)
        if total > allowed.get(relative, 0):
            for number, line, _ in hits:
                problems.append(f"{relative}:{number}: {what} written again: {line}")
    for relative, expected in home.items():
        total = sum(h for _, _, h in found.get(relative, []))
        if total != expected:
            problems.append(f"{relative}: {what} written {total} times there, expected {expected}")
    return problems


def main() -> int:
    root = pathlib.Path(sys.argv[1])
    files = []
    for folder in SEARCHED:
        for p in sorted((root / folder).rglob("*")):
            if p.suffix in SUFFIXES and p.is_file():
                files.append((p, p.relative_to(root).as_posix()))
    problems = check("the default budget (use kDefaultBudget)", count(files, BUDGET),
                     BUDGET_HOME, BUDGET_ELSEWHERE)
    problems += check("a learner parameter's name (use learner_param_schema.h)",
                      count(files, NAMES), NAMES_HOME, NAMES_ELSEWHERE)
    for p in problems:
        print(p)
    print(f"checked {len(files)} files: " + ("ok" if not problems else f"{len(problems)} problems"))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
