"""observation_space and action_space: ltt.spaces' stand-ins (used without gymnasium), and the
gymnasium path, run here against a tiny fake gymnasium module put first on sys.path."""

import os
import pathlib
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import ltt
from ltt.spaces import Box, Discrete


def test_discrete_has_gymnasiums_interface():
    space = Discrete(4, seed=3)
    assert space.n == 4 and space.start == 0 and space.shape == () and space.dtype == np.int64
    draws = {int(space.sample()) for _ in range(200)}
    assert draws == {0, 1, 2, 3}
    assert all(isinstance(space.sample(), np.int64) for _ in range(3))
    assert space.contains(0) and space.contains(np.int64(3)) and space.contains(np.array(2))
    assert not space.contains(4) and not space.contains(-1) and not space.contains(1.0)
    assert not space.contains(np.array([1])) and not space.contains("1")
    assert 2 in space and 7 not in space
    assert Discrete(3, start=1).contains(3) and not Discrete(3, start=1).contains(0)
    assert repr(space) == "Discrete(4)" and space == Discrete(4) and space != Discrete(3)
    with pytest.raises(ValueError):
        Discrete(0)


def test_discrete_sample_honours_an_int8_mask_as_gymnasium_does():
    space = Discrete(4, seed=1)
    mask = np.array([0, 1, 0, 1], dtype=np.int8)
    assert {int(space.sample(mask)) for _ in range(100)} == {1, 3}
    assert space.sample(np.zeros(4, np.int8)) == 0  # nothing allowed: start
    with pytest.raises(ValueError, match="int8"):
        space.sample(mask.astype(bool))  # Gymnasium asserts int8 too
    with pytest.raises(ValueError, match="int8"):
        space.sample(np.ones(3, np.int8))
    with pytest.raises(ValueError, match="0 or 1"):
        space.sample(np.array([0, 2, 0, 0], np.int8))


def test_seeding_makes_samples_repeat():
    a, b = Discrete(4), Discrete(4)
    assert a.seed(11) == 11 and b.seed(11) == 11
    assert [a.sample() for _ in range(20)] == [b.sample() for _ in range(20)]
    boxes = Box(-1.0, 1.0, (3,), seed=2), Box(-1.0, 1.0, (3,), seed=2)
    np.testing.assert_array_equal(boxes[0].sample(), boxes[1].sample())
    assert isinstance(Discrete(2).seed(), int)  # a fresh seed, returned


def test_box_has_gymnasiums_interface():
    box = Box(0.0, 1.0, (4, 5), np.float32, seed=0)
    assert box.shape == (4, 5) and box.dtype == np.float32
    assert box.low.shape == (4, 5) and box.low.dtype == np.float32 and (box.high == 1).all()
    assert box.is_bounded() and box.is_bounded("below")
    x = box.sample()
    assert x.shape == (4, 5) and x.dtype == np.float32 and box.contains(x) and x in box
    assert not box.contains(np.full((4, 5), 2.0, np.float32))
    assert not box.contains(np.zeros((5, 4), np.float32))
    assert not box.contains(np.zeros((4, 5), np.float64))  # float64 does not cast safely
    assert box.contains(np.zeros((4, 5), np.int8).tolist())  # a list, converted
    assert not box.contains("nonsense")
    with pytest.raises(ValueError, match="mask"):
        box.sample(np.ones((4, 5), np.int8))
    assert repr(box) == "Box(0.0, 1.0, (4, 5), float32)" and box == Box(0.0, 1.0, (4, 5))

    free = Box(-np.inf, np.inf, (2, 3), np.float32, seed=1)
    assert not free.is_bounded("below") and not free.is_bounded("above")
    assert np.isfinite(free.sample()).all() and free.contains(np.full((2, 3), 1e30, np.float32))
    half = Box(np.array([0.0, -np.inf]), np.array([np.inf, 0.0]), seed=1)
    assert half.shape == (2,)
    s = half.sample()
    assert s[0] >= 0 and s[1] <= 0
    ints = Box(-1, 9, (4, 2), np.int32, seed=4)
    drawn = np.array([ints.sample() for _ in range(200)])
    assert drawn.dtype == np.int32 and drawn.min() == -1 and drawn.max() == 9
    with pytest.raises(ValueError, match="low bound"):
        Box(1.0, 0.0, (2,))


@pytest.mark.skipif(ltt.GYMNASIUM, reason="gymnasium is installed: ltt.Env uses its spaces")
def test_without_gymnasium_the_env_uses_the_stand_ins():
    env = ltt.make("pacman")
    assert type(env.observation_space) is Box and type(env.action_space) is Discrete
    assert isinstance(env, ltt._env.EnvBase)
    assert env.observation_space == Box(-np.inf, np.inf, (4, 7), np.float32)
    env.reset(seed=4)
    first = env.np_random.random()
    env.reset(seed=4)
    assert env.np_random.random() == first  # reset(seed) seeds np_random, as in Gymnasium
    with ltt.make("gridworld") as grid:  # a context manager that closes, as gymnasium.Env
        assert grid.observation_space == Box(0.0, 1.0, (4, 400), np.float32)


FAKE_GYMNASIUM = '''
"""A stand-in for gymnasium with the names ltt.Env uses, recording what it is given."""
import numpy as np

class Env:
    made = []
    def reset(self, *, seed=None, options=None):
        Env.made.append(("reset", seed))
        self.np_random = np.random.default_rng(seed)
    def close(self):
        pass
'''

FAKE_SPACES = '''
class Box:
    def __init__(self, low, high, shape=None, dtype=None, seed=None):
        self.low, self.high, self.shape, self.dtype = low, high, shape, dtype

class Discrete:
    def __init__(self, n, seed=None, start=0):
        self.n = n
'''

CHECK = '''
import numpy as np
import gymnasium
import ltt
assert ltt.GYMNASIUM, "ltt did not take the gymnasium path"
env = ltt.make("mountain-car")
assert isinstance(env, gymnasium.Env)
box, discrete = env.observation_space, env.action_space
assert type(box) is gymnasium.spaces.Box and type(discrete) is gymnasium.spaces.Discrete
assert (box.low, box.high, box.shape, box.dtype) == (0.0, 1.0, (4, env.num_features), np.float32)
assert discrete.n == 4
dense = ltt.make("pacman").observation_space
assert (dense.low, dense.high, dense.shape) == (-np.inf, np.inf, (4, 7))
obs, info = env.reset(seed=9)
assert gymnasium.Env.made == [("reset", 9)]  # gymnasium.Env.reset saw the seed
assert obs.shape == (4, env.num_features) and info["action_mask"].tolist() == [1, 1, 1, 0]
obs, reward, terminated, truncated, info = env.step(2)
assert reward == -1.0 and not (terminated or truncated)
print("gymnasium path ok")
'''


def test_with_gymnasium_the_env_is_a_gymnasium_env_with_its_spaces(tmp_path):
    package = tmp_path / "gymnasium"
    package.mkdir()
    (package / "__init__.py").write_text(FAKE_GYMNASIUM + "\nfrom gymnasium import spaces\n")
    (package / "spaces.py").write_text(FAKE_SPACES)
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(tmp_path), env.get("PYTHONPATH", "")])
    out = subprocess.run([sys.executable, "-c", CHECK], env=env, capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert "gymnasium path ok" in out.stdout
