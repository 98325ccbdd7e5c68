#!/usr/bin/python3
"""`ltt play` as a user runs it: bad command lines get one clear error and a non-zero exit;
a real server on a free port records games (finished and abandoned) in a store that
`ltt stats` and `ltt export` read, keeps what a store already holds, and refuses a second
writer.

Usage: cli_test.py LTT ACTING_POLICY
"""
import csv
import json
import os
import signal
import socket
import sqlite3
import subprocess
import sys
import tempfile
import urllib.error
import urllib.request

LTT, POLICY = sys.argv[1], sys.argv[2]
failures = []


def check(ok, message):
    if not ok:
        failures.append(message)
        print("FAIL: " + message)


def run(args, timeout=30):
    return subprocess.run([LTT] + args, capture_output=True, text=True, timeout=timeout)


def bad(args, code, needle):
    r = run(args)
    first = r.stderr.strip().splitlines()[0] if r.stderr.strip() else ""
    check(r.returncode == code, "%s: exit %d, expected %d (%s)" % (args, r.returncode, code, r.stderr))
    check(needle in first, "%s: first error line %r does not name %r" % (args, first, needle))


def http(method, url, body=None):
    data = None if body is None else json.dumps(body).encode()
    req = urllib.request.Request(url, data=data, method=method)
    if data is not None:
        req.add_header("Content-Type", "application/json")
    with urllib.request.urlopen(req, timeout=10) as res:
        return json.loads(res.read())


class Play:
    def __init__(self, args):
        self.proc = subprocess.Popen([LTT, "play", "--port", "0", "--manual-step"] + args,
                                     stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        line = self.proc.stdout.readline()
        if not line.startswith("ltt play: http://"):
            raise SystemExit("FAIL: no URL line: %r %s" % (line, self.proc.stderr.read()))
        self.url = line.split()[-1]

    def new_game(self):
        return http("POST", self.url + "api/game", {})["id"]

    def step(self, game, n):
        return http("POST", self.url + "api/game/" + game + "/step", {"steps": n})

    def stop(self):
        self.proc.send_signal(signal.SIGINT)
        out, err = self.proc.communicate(timeout=30)
        return self.proc.returncode, out, err


def main():
    tmp = tempfile.mkdtemp(prefix="ltt-play-cli-")
    store = os.path.join(tmp, "study.db")

    # bad inputs: one line naming the value, non-zero exit
    bad(["play", "--teacher", "bogus"], 2, "bogus")
    bad(["play", "--teacher", "importance:t=x", "--acting-policy", POLICY], 2, "t=x")
    bad(["play", "--teacher", "importance"], 2, "--acting-policy")
    bad(["play", "--teacher", "early", "--acting-policy", os.path.join(tmp, "missing.policy")],
        1, "missing.policy")
    bad(["play", "--policy", os.path.join(tmp, "none.policy")], 1, "none.policy")
    bad(["play", "--port", "70000"], 1, "70000")
    bad(["play", "--port", "eighty"], 1, "eighty")
    bad(["play", "--mode", "follow"], 1, "follow")
    bad(["play", "--player", "a b"], 1, "a b")
    bad(["play", "--step-ms", "0"], 1, "0")
    busy = socket.socket()
    busy.bind(("127.0.0.1", 0))
    busy.listen(1)
    bad(["play", "--port", str(busy.getsockname()[1])], 2, "cannot listen")
    busy.close()
    # a non-loopback address is warned about (this one is no address of this machine)
    r = run(["play", "--host", "192.0.2.1", "--port", "0"])
    check("warning" in r.stderr and "192.0.2.1" in r.stderr, "no warning for --host 192.0.2.1: " + r.stderr)
    check(r.returncode == 2, "binding 192.0.2.1 should fail with exit 2, got %d" % r.returncode)

    # a study: two conditions, finished and abandoned games, in one store
    play = Play(["--teacher", "early", "--acting-policy", POLICY, "--budget", "3",
                 "--store", store, "--player", "alice"])
    second = subprocess.run([LTT, "play", "--port", "0", "--store", store], capture_output=True,
                            text=True, timeout=30)
    check(second.returncode == 2 and "in use" in second.stderr,
          "a second server on the same store was not refused: %s" % second.stderr)
    a = play.new_game()
    st = play.step(a, 100000)
    check(st["game_over"] and st["hints_used"] == 3, "game a: %r" % st)
    length_a = st["step"]
    b = play.new_game()
    play.step(b, 25)
    code, out, err = play.stop()
    check(code == 0, "ltt play exit %d: %s" % (code, err))
    check("2 stored" in out, "ltt play did not report 2 games stored: " + out)

    play = Play(["--store", store, "--player", "bob"])
    c = play.new_game()
    st_c = play.step(c, 100000)
    code, out, err = play.stop()
    check(code == 0 and "1 stored" in out, "second run: %d %s %s" % (code, out, err))

    r = run(["stats", store, "--json"])
    check(r.returncode == 0, "ltt stats failed: " + r.stderr)
    stats = json.loads(r.stdout)
    arms = {a["arm"]: a for a in stats["arms"]}
    check(set(arms) == {"early", "none"}, "arms %r" % sorted(arms))
    check(arms["early"]["n"] == 1 and arms["early"]["failed"] == 1, "early arm %r" % arms["early"])
    check(arms["none"]["n"] == 1 and arms["none"]["mean"] == st_c["score"], "none arm %r" % arms["none"])
    check(arms["early"]["advice_used_mean"] == 3, "hints of the early game %r" % arms["early"])
    r = run(["stats", store])
    check(r.returncode == 0 and "early" in r.stdout, "ltt stats text: " + r.stderr)

    out_dir = os.path.join(tmp, "csv")
    r = run(["export", store, "--csv", out_dir])
    check(r.returncode == 0, "ltt export failed: " + r.stderr)
    with open(os.path.join(out_dir, "trials.csv")) as f:
        trials = list(csv.DictReader(f))
    players = sorted((t["arm"], t["player"], t["failed"]) for t in trials)
    check(len(trials) == 3, "trials.csv rows %d" % len(trials))
    check(("early", "alice", "false") in players and ("early", "alice", "true") in players
          and ("none", "bob", "false") in players,
          "trials.csv players %r" % players)
    with open(os.path.join(out_dir, "episodes.csv")) as f:
        lengths = sorted(int(e["length"]) for e in csv.DictReader(f))
    check(length_a in lengths and 25 in lengths, "episodes.csv lengths %r" % lengths)

    # the steps: one artifact a game, one line a step (plus a header)
    db = sqlite3.connect("file:%s?mode=ro" % store, uri=True)
    rows = db.execute("SELECT name, text FROM artifacts WHERE name LIKE 'play/steps/%' "
                      "ORDER BY name").fetchall()
    db.close()
    check([n for n, _ in rows] == ["play/steps/early/0", "play/steps/early/1", "play/steps/none/0"],
          "step artifacts %r" % [n for n, _ in rows])
    lines = rows[0][1].splitlines()
    check(len(lines) == 1 + length_a, "steps of game a: %d lines for %d steps" % (len(lines), length_a))
    hinted = [l.split("\t") for l in lines[1:] if l.split("\t")[3] != "-"]
    check(len(hinted) == 3 and all(h[0] in ("0", "1", "2") for h in hinted), "hint rows %r" % hinted[:3])

    # Q-Teaching as a condition: a learned teacher (a tiny one here) in its own store, then
    # merged with the study's store into one that stats reads
    teacher = os.path.join(tmp, "q.teacher")
    r = run(["train-teacher", "--teacher", "qteach-off", "--acting-policy", POLICY,
             "--sessions", "2", "--horizon", "3", "--budget", "20", "--out", teacher])
    check(r.returncode == 0, "train-teacher failed: " + r.stderr)
    q_store = os.path.join(tmp, "qteach.db")
    play = Play(["--teacher", "qteach-off:policy=" + teacher, "--acting-policy", POLICY,
                 "--store", q_store, "--player", "carol"])
    st_q = play.step(play.new_game(), 100000)
    code, out, err = play.stop()
    check(code == 0 and "1 stored" in out and st_q["game_over"], "qteach run: %s %s" % (out, err))
    merged = os.path.join(tmp, "merged.db")
    r = run(["merge", merged, store, q_store])
    check(r.returncode == 0, "merge failed: " + r.stderr)
    r = run(["stats", merged, "--json"])
    arms = sorted(a["arm"] for a in json.loads(r.stdout)["arms"]) if r.returncode == 0 else []
    check(arms == ["early", "none", "qteach-off:policy=" + teacher], "merged arms %r" % arms)

    # an agent plays: keys from the page do not steer it, its own moves score
    play = Play(["--policy", POLICY, "--teacher", "importance:t=200", "--acting-policy", POLICY])
    game = play.new_game()
    keyed = http("POST", play.url + "api/game/" + game + "/key", {"key": "DOWN"})
    st = play.step(game, 300)
    play.stop()
    check(st["agent"] and st["condition"] == "agent/importance:t=200", "agent state %r" % st)
    check(keyed["key"] != "DOWN", "the page's key steered the agent")
    check(st["score"] > 300, "the agent scored only %r in 300 steps" % st["score"])

    print("%d failures" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
