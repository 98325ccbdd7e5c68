"""ltt.make_vec: n environments stepped together in C++, the same simulation as ltt.make."""

import numpy as np
import pytest

import ltt


def random_actions(mask, rng):
    """A uniformly random legal action id per environment, from the (n, 4) mask."""
    return np.argmax(rng.random(mask.shape) * mask, axis=1)


def run(vec, steps, seed):
    """Steps `vec` under seeded random legal actions; copies of every output."""
    rng = np.random.default_rng(seed)
    obs, info = vec.reset()
    out = [(obs.copy(), info["action_mask"].copy())]
    for _ in range(steps):
        obs, reward, terminated, truncated, info = vec.step(random_actions(info["action_mask"], rng))
        out.append((obs.copy(), reward.copy(), terminated.copy(), truncated.copy(),
                    info["action_mask"].copy(), info["score"].copy(), info["steps"].copy(),
                    info["episode"].copy()))
    return out


@pytest.mark.parametrize("domain,view", [("pacman", "custom"), ("mountain-car", "tiles"),
                                         ("gridworld", "table"), ("gridworld", "coords")])
def test_shapes_dtypes_and_zero_rows_for_illegal_actions(domain, view):
    vec = ltt.make_vec(domain, n=5, features=view, seed=3)
    assert (vec.num_envs, vec.threads, vec.action_space_n, vec.view) == (5, 1, 4, view)
    obs, info = vec.reset()
    rng = np.random.default_rng(0)
    for _ in range(30):
        mask = info["action_mask"]
        assert obs.dtype == np.float32 and obs.shape == (5, 4, vec.num_features)
        assert mask.dtype == np.bool_ and mask.shape == (5, 4)
        assert not obs[~mask].any()
        assert not obs.flags.writeable
        if vec.sparse:
            active = info["active"]
            assert active.dtype == np.int32 and active.shape[:2] == (5, 4)
            assert (active[~mask] == -1).all()
            for i, a in zip(*np.nonzero(mask)):
                assert obs[i, a].sum() == active.shape[2]
                assert (obs[i, a, active[i, a]] == 1).all()
        obs, reward, terminated, truncated, info = vec.step(random_actions(mask, rng))
        assert reward.dtype == np.float64 and reward.shape == (5,)
        assert terminated.dtype == np.bool_ and truncated.dtype == np.bool_
        assert info["score"].shape == (5,) and info["steps"].dtype == np.int32


def test_pacman_masks_are_not_all_legal():
    vec = ltt.make_vec("pacman", n=2)
    _, info = vec.reset()
    assert info["action_mask"].tolist() == [[False, True, False, True]] * 2


@pytest.mark.parametrize("domain,params", [("pacman", {}), ("gridworld", {"slip": 0.3})])
def test_the_thread_count_does_not_change_the_results(domain, params):
    one = run(ltt.make_vec(domain, n=7, threads=1, seed=5, **params), 150, 1)
    two = run(ltt.make_vec(domain, n=7, threads=2, seed=5, **params), 150, 1)
    three = run(ltt.make_vec(domain, n=7, threads=3, seed=5, **params), 150, 1)
    assert one[-1][7].sum() >= 2  # episodes ended and restarted on the way
    for a, b, c in zip(one, two, three):
        for x, y, z in zip(a, b, c):
            np.testing.assert_array_equal(x, y)
            np.testing.assert_array_equal(x, z)
    other = run(ltt.make_vec(domain, n=7, threads=2, seed=6, **params), 150, 1)
    assert any(not np.array_equal(a[0], b[0]) for a, b in zip(one, other))


@pytest.mark.parametrize("domain,params,steps", [("gridworld", {"slip": 0.3}, 400),
                                                 ("pacman", {}, 400)])
def test_each_environment_is_the_single_environment_of_its_seed(domain, params, steps):
    """Environment i plays ltt.make(seed=vec.env_seed(i)) episode by episode, auto-reset
    being the single environment's reset() on the step after an episode ends."""
    n = 3
    vec = ltt.make_vec(domain, n=n, threads=2, seed=11, **params)
    singles = [ltt.make(domain, seed=vec.env_seed(i), **params) for i in range(n)]
    obs, info = vec.reset()
    single_infos = [env.reset()[1] for env in singles]
    ended = [False] * n
    episodes_seen = 0
    rng = np.random.default_rng(2)
    for _ in range(steps):
        actions = random_actions(info["action_mask"], rng)
        obs, reward, terminated, truncated, info = vec.step(actions)
        for i, env in enumerate(singles):
            if ended[i]:
                single_obs, single_info = env.reset()
                single_reward, single_term, single_trunc = 0.0, False, False
                episodes_seen += 1
            else:
                single_obs, single_reward, single_term, single_trunc, single_info = env.step(
                    int(actions[i]))
            # one layout: the single environment's (4, features) is the vector's row i
            np.testing.assert_array_equal(obs[i], single_obs)
            np.testing.assert_array_equal(obs[i, single_info["legal_actions"]],
                                          single_info["legal_obs"])
            np.testing.assert_array_equal(info["action_mask"][i],
                                          single_info["action_mask"].astype(bool))
            if vec.sparse:
                np.testing.assert_array_equal(info["active"][i], single_info["active"])
            assert (reward[i], terminated[i], truncated[i]) == (single_reward, single_term,
                                                               single_trunc)
            assert (info["score"][i], info["steps"][i]) == (single_info["score"],
                                                           single_info["steps"])
            ended[i] = single_term or single_trunc
    assert episodes_seen >= 3


def test_auto_reset_starts_the_next_episode_on_the_step_after_the_end():
    vec = ltt.make_vec("gridworld", n=2, slip=0.0)
    obs, info = vec.reset()
    assert info["episode"].tolist() == [0, 0]
    # environment 0 walks into the left border until the step limit; 1 goes up the left side
    for k in range(100):
        obs, reward, terminated, truncated, info = vec.step(np.array([3, 0]))
        if k < 99:
            assert not truncated[0]
    assert truncated[0] and not terminated[0] and info["steps"][0] == 100
    assert info["score"][0] == -100.0 and info["episode"][0] == 0
    # the next step ignores environment 0's action (even an illegal one is not checked)
    obs, reward, terminated, truncated, info = vec.step(np.array([99, 0]))
    assert (reward[0], terminated[0], truncated[0]) == (0.0, False, False)
    assert (info["steps"][0], info["score"][0], info["episode"][0]) == (0, 0.0, 1)
    assert obs[0, 0, 9 * 10 * 4] == 1.0  # the start cell (9, 0) in the table view's up row


def test_sizes_are_bounded_with_an_error_naming_the_limit():
    # 10**9 Pac-Man environments once asked for about 24 GB before failing
    with pytest.raises(ValueError, match=r"make_vec: n = 1000000000: expected a whole number in 1\.\.4096"):
        ltt.make_vec("pacman", n=10**9)
    with pytest.raises(ValueError, match=r"n = 4097: expected a whole number in 1\.\.4096"):
        ltt.make_vec("gridworld", n=4097)
    with pytest.raises(ValueError, match=r"n = 0: expected"):
        ltt.make_vec("pacman", n=0)
    with pytest.raises(ValueError, match=r"n = 2\*\*70|n = 1180591620717411303424: expected"):
        ltt.make_vec("pacman", n=2**70)
    with pytest.raises(ValueError, match=r"n = True: a bool"):
        ltt.make_vec("pacman", n=True)
    with pytest.raises(ValueError, match=r"threads = 3: expected a whole number in 1\.\.2"):
        ltt.make_vec("pacman", n=2, threads=3)
    with pytest.raises(ValueError, match=r"threads = 257: expected a whole number in 1\.\.256"):
        ltt.make_vec("gridworld", n=300, threads=257)
    with pytest.raises(ValueError, match=r"bench_vec_cpp: n = 100000: expected"):
        ltt.bench_vec_cpp("pacman", n=100000, threads=1, seconds=0.01)
    with pytest.raises(ValueError, match=r"seconds"):
        ltt.bench_vec_cpp("gridworld", n=1, threads=1, seconds=1e9)
    assert ltt.make_vec("gridworld", n=np.int64(3)).num_envs == 3


def test_illegal_actions_and_bad_shapes_raise_value_error():
    vec = ltt.make_vec("pacman", n=4)
    vec.reset()
    with pytest.raises(ValueError, match=r"environment 2: action 0 is not legal \(legal: 1, 3\)"):
        vec.step(np.array([1, 1, 0, 1]))
    with pytest.raises(ValueError, match=r"environment 0: action 7 is not legal"):
        vec.step(np.array([7, 1, 1, 1]))
    with pytest.raises(ValueError, match=r"expected \(4,\)"):
        vec.step(np.array([1, 1, 1]))
    with pytest.raises(ValueError, match=r"dtype float64: expected integer action ids"):
        vec.step(np.array([1.0, 1.0, 1.0, 1.0]))
    # nothing moved: the first legal step still starts from step 0
    _, _, _, _, info = vec.step(np.array([1, 1, 1, 1], dtype=np.int32))
    assert info["steps"].tolist() == [1, 1, 1, 1]
    _, _, _, _, info = vec.step([1, 1, 1, 1])  # a list of ids is an integer array too
    assert info["steps"].tolist() == [2, 2, 2, 2]


def test_bad_arguments_raise_value_error():
    with pytest.raises(ValueError, match="threads = 3: expected a whole number in 1..2"):
        ltt.make_vec("pacman", n=2, threads=3)
    with pytest.raises(ValueError, match="n = 0"):
        ltt.make_vec("pacman", n=0)
    with pytest.raises(ValueError, match="no feature view 'table' \\(expected depth or custom\\)"):
        ltt.make_vec("pacman", features="table")
    with pytest.raises(ValueError, match="slip"):
        ltt.make_vec("gridworld", slip=-1)


def test_outputs_are_views_of_the_buffers_updated_in_place():
    vec = ltt.make_vec("gridworld", n=2)
    obs, info = vec.reset()
    obs2, _, _, _, info2 = vec.step(np.array([1, 1]))
    assert obs2 is obs and info2 is info  # the same arrays, refreshed by each step


def test_the_cpp_loop_runs():
    assert ltt.bench_vec_cpp("gridworld", 4, 2, 0.01) > 0
