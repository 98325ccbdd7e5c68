#!/usr/bin/env python3
"""A DQN student in PyTorch, advised by ltt's teachers in Ms. Pac-Man.

The student is an ltt.Student written in Python: ltt runs the game, extracts the features of
every legal move, picks the move from the Q-values the student returns (first maximum, or an
epsilon-uniform move while training, from the trial's seeded stream), lets the teacher replace
it with the acting policy's move when it advises, and calls the student back with the move that
was executed. The network scores one move at a time from that move's feature row (an
"action-in" Q-network), so it needs no fixed action layout: Pac-Man has 2 to 4 legal moves.

    PYTHONPATH=build/python /usr/bin/python3 examples/dqn_student.py            # the study
    PYTHONPATH=build/python /usr/bin/python3 examples/dqn_student.py --smoke    # a few hundred steps

It compares no advice, Early advising and Importance advising (t = 200) over a few seeds and
prints each teacher's average score (the mean of its evaluation points) and the advice used.
docs/python.md reports a longer run.
"""

import argparse
import json
import pathlib
import sys
import time

import numpy as np
import torch

import ltt

ROOT = pathlib.Path(__file__).resolve().parents[1]
ACTING_POLICY = ROOT / "data" / "policies" / "paper-acting-custom-q.policy"


class QNetwork(torch.nn.Module):
    """Q(s, a) from the feature row of move a in state s: one hidden layer."""

    def __init__(self, features, hidden):
        super().__init__()
        self.layers = torch.nn.Sequential(
            torch.nn.Linear(features, hidden), torch.nn.ReLU(), torch.nn.Linear(hidden, 1))

    def forward(self, rows):  # (..., features) -> (...)
        return self.layers(rows).squeeze(-1)


class DQNStudent(ltt.Student):
    """Deep Q-learning with experience replay and a target network, over ltt's features.

    Rewards are divided by `reward_scale` before learning (Pac-Man's pellets are 10 points and
    its ghosts up to 1600), so the network's outputs stay near 1.
    """

    def __init__(self, view="custom", features=7, hidden=32, epsilon=0.05, gamma=0.99,
                 learning_rate=1e-3, batch=32, replay=20000, train_every=4, target_every=500,
                 warmup=200, reward_scale=100.0, max_actions=4):
        super().__init__(view=view, epsilon=epsilon)
        self.features, self.hidden, self.gamma = features, hidden, gamma
        self.learning_rate, self.batch, self.train_every = learning_rate, batch, train_every
        self.target_every, self.warmup, self.reward_scale = target_every, warmup, reward_scale
        self.capacity, self.max_actions = replay, max_actions
        self.steps = 0
        self.updates = 0

    def begin_trial(self, seed):
        # every random number of the student flows from the trial's seed: the network's
        # initial weights and the replay samples
        torch.manual_seed(seed)
        self.rng = np.random.default_rng(seed)
        self.net = QNetwork(self.features, self.hidden)
        self.target = QNetwork(self.features, self.hidden)
        self.target.load_state_dict(self.net.state_dict())
        self.optimiser = torch.optim.Adam(self.net.parameters(), lr=self.learning_rate)
        n, a, f = self.capacity, self.max_actions, self.features
        self.taken = np.zeros((n, f), np.float32)      # the executed move's row
        self.reward = np.zeros(n, np.float32)
        self.next_rows = np.zeros((n, a, f), np.float32)
        self.next_legal = np.zeros((n, a), bool)
        self.ended = np.zeros(n, bool)
        self.stored = 0

    def q_values(self, obs):
        with torch.no_grad():
            return self.net(torch.from_numpy(obs.astype(np.float32))).double().numpy()

    def start_episode(self, obs, test):
        self.obs = obs
        return self.q_values(obs)

    def step(self, executed, reward, next_obs, test):
        if not test:
            self.remember(self.obs[executed], reward, next_obs)
            self.steps += 1
            if self.stored >= self.warmup and self.steps % self.train_every == 0:
                self.learn()
        if next_obs is None:
            return None
        self.obs = next_obs
        return self.q_values(next_obs)

    def remember(self, row, reward, next_obs):
        i = self.stored % self.capacity
        self.taken[i] = row
        self.reward[i] = reward / self.reward_scale
        self.next_legal[i] = False
        self.ended[i] = next_obs is None
        if next_obs is not None:
            k = next_obs.shape[0]
            self.next_rows[i, :k] = next_obs
            self.next_rows[i, k:] = 0.0
            self.next_legal[i, :k] = True
        self.stored += 1

    def learn(self):
        picks = self.rng.integers(0, min(self.stored, self.capacity), self.batch)
        taken = torch.from_numpy(self.taken[picks])
        reward = torch.from_numpy(self.reward[picks])
        next_rows = torch.from_numpy(self.next_rows[picks])
        legal = torch.from_numpy(self.next_legal[picks])
        ended = torch.from_numpy(self.ended[picks])
        with torch.no_grad():
            next_q = self.target(next_rows).masked_fill(~legal, -np.inf).max(dim=1).values
            next_q = torch.where(ended, torch.zeros_like(next_q), next_q)
            goal = reward + self.gamma * next_q
        loss = torch.nn.functional.smooth_l1_loss(self.net(taken), goal)
        self.optimiser.zero_grad()
        loss.backward()
        self.optimiser.step()
        self.updates += 1
        if self.updates % self.target_every == 0:
            self.target.load_state_dict(self.net.state_dict())


def run(teachers, seeds, protocol, budget, acting, student_options):
    rows = []
    for teacher in teachers:
        for seed in seeds:
            start = time.perf_counter()
            student = DQNStudent(**student_options)
            result = ltt.run_trial(domain="pacman", student=student, teacher=teacher,
                                   acting_policy=acting if teacher != "none" else None,
                                   budget=budget, protocol=protocol, seed=seed)
            rows.append({"teacher": teacher, "seed": seed,
                         "average_score": float(result["average_score"]),
                         "final_score": float(result["curve"]["mean_score"][-1]),
                         "advice_used": int(result["advice_used"]),
                         "training_steps": int(result["episodes"]["length"].sum()),
                         "seconds": time.perf_counter() - start})
    return rows


def summarise(rows, teachers):
    lines = ["| teacher | trials | average score: mean ± sd | final score: mean | advice used "
             "| training steps | seconds |", "|---|---|---|---|---|---|---|"]
    for teacher in teachers:
        mine = [r for r in rows if r["teacher"] == teacher]
        scores = np.array([r["average_score"] for r in mine])
        lines.append("| {} | {} | {:.1f} ± {:.1f} | {:.1f} | {:.0f} | {:.0f} | {:.0f} |".format(
            teacher, len(mine), scores.mean(), scores.std(ddof=1) if len(mine) > 1 else 0.0,
            np.mean([r["final_score"] for r in mine]),
            np.mean([r["advice_used"] for r in mine]),
            np.mean([r["training_steps"] for r in mine]), sum(r["seconds"] for r in mine)))
    return "\n".join(lines)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--episodes", type=int, default=60, help="training episodes per trial")
    parser.add_argument("--eval-every", type=int, default=10)
    parser.add_argument("--eval-games", type=int, default=5)
    parser.add_argument("--budget", type=int, default=300, help="pieces of advice per trial")
    parser.add_argument("--seeds", type=int, default=3, help="trials per teacher (seeds 1..N)")
    parser.add_argument("--teachers", default="none,early,importance:t=200",
                        help="teacher specs separated by ',' (or ';' when one has a comma)")
    parser.add_argument("--json", help="also write the per-trial rows to this file")
    parser.add_argument("--smoke", action="store_true",
                        help="a few hundred steps: one seed, two episodes, tiny replay warm-up")
    args = parser.parse_args(argv)

    torch.set_num_threads(1)  # a tiny network: threads cost more than they give
    # a teacher with two parameters has a comma of its own ("joint:ask=20,t=200"): then
    # separate the teachers with ';'
    sep = ";" if ";" in args.teachers else ","
    teachers = [t for t in args.teachers.split(sep) if t]
    protocol = dict(episodes=args.episodes, eval_every=args.eval_every,
                    eval_games=args.eval_games)
    options = {}
    seeds = list(range(1, args.seeds + 1))
    if args.smoke:
        protocol = dict(episodes=2, eval_every=1, eval_games=1)
        seeds = [1]
        options = dict(warmup=32, target_every=20)
    acting = ltt.load_policy(str(ACTING_POLICY))
    rows = run(teachers, seeds, protocol, args.budget, acting, options)
    print(summarise(rows, teachers))
    if args.json:
        pathlib.Path(args.json).write_text(json.dumps(rows, indent=1) + "\n")
    return rows


if __name__ == "__main__":
    sys.exit(0 if main() else 1)
