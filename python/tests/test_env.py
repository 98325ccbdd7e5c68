"""ltt.make: one Gymnasium-shaped environment of each registered domain."""

import numpy as np
import pytest

import ltt

DOMAINS = [("pacman", "custom"), ("pacman", "depth"), ("mountain-car", "tiles"),
           ("gridworld", "table"), ("gridworld", "coords")]


def random_action(info, rng):
    return int(rng.choice(info["legal_actions"]))


def with_field(state, index, value):
    """A Pac-Man state string with comma-separated field `index` (from 0) replaced."""
    fields = state.split(",")
    fields[index] = value
    return ",".join(fields)


@pytest.mark.parametrize("domain,view", DOMAINS)
def test_fixed_shape_observations_masks_and_legal_rows(domain, view):
    env = ltt.make(domain, features=view)
    assert env.domain == domain and env.view == view
    assert env.action_space_n == env.action_space.n == 4
    features = env.num_features
    assert len(env.feature_names) == features == ltt.domain_info(domain)["views"][view]["features"]
    assert env.observation_space.shape == (4, features)
    assert env.observation_space.dtype == np.float32
    rng = np.random.default_rng(0)
    obs, info = env.reset(seed=2)
    for _ in range(60):
        legal = info["legal_actions"]
        assert obs.dtype == np.float32 and obs.shape == (4, features)
        assert env.observation_space.contains(obs)
        mask = info["action_mask"]
        assert mask.dtype == np.int8 and mask.shape == (4,)
        assert sorted(np.flatnonzero(mask).tolist()) == sorted(legal)
        # row a is action id a; the rows of actions that are not legal are zero
        assert not obs[mask == 0].any()
        legal_obs = info["legal_obs"]
        assert legal_obs.dtype == np.float32 and legal_obs.shape == (len(legal), features)
        np.testing.assert_array_equal(legal_obs, obs[legal])
        if env.sparse:
            active = info["active"]
            assert active.dtype == np.int32 and active.shape == (4, env.active_per_row)
            assert (active[mask == 0] == -1).all() and (active[mask == 1] >= 0).all()
            dense = np.zeros_like(obs)
            for a in legal:
                dense[a, active[a]] = 1.0
            np.testing.assert_array_equal(obs, dense)
        else:
            assert "active" not in info and env.active_per_row == 0
        obs, reward, terminated, truncated, info = env.step(random_action(info, rng))
        assert isinstance(reward, float)
        if terminated or truncated:
            obs, info = env.reset()
    assert env.view == view


@pytest.mark.parametrize("domain,view", DOMAINS)
def test_spaces_describe_the_observations_and_actions(domain, view):
    env = ltt.make(domain, features=view)
    box, discrete = env.observation_space, env.action_space
    if env.sparse:  # one-hot rows
        assert (box.low == 0).all() and (box.high == 1).all()
    else:
        assert np.isneginf(box.low).all() and np.isposinf(box.high).all()
    assert discrete.contains(3) and not discrete.contains(4) and not discrete.contains(-1)
    assert box.contains(np.zeros((4, env.num_features), np.float32))
    assert not box.contains(np.zeros((3, env.num_features), np.float32))
    discrete.seed(5)
    obs, info = env.reset(seed=5)
    for _ in range(40):
        action = discrete.sample(info["action_mask"])  # a legal id, drawn as Gymnasium does
        assert int(action) in info["legal_actions"]
        obs, _, terminated, truncated, info = env.step(action)  # numpy integers are ids too
        assert obs in box
        if terminated or truncated:
            obs, info = env.reset()


def test_mountain_car_has_three_actions_in_the_four_id_layout():
    env = ltt.make("mountain-car")
    obs, info = env.reset()
    assert info["action_mask"].tolist() == [1, 1, 1, 0] and info["legal_actions"] == [0, 1, 2]
    assert not obs[3].any() and obs[:3].sum(axis=1).tolist() == [env.active_per_row] * 3


def test_reset_takes_gymnasiums_keywords():
    env = ltt.make("gridworld")
    obs, info = env.reset(seed=3, options=None)
    assert obs.shape == (4, 400) and info["steps"] == 0
    with pytest.raises(ValueError, match="options"):
        env.reset(options={"state": "row=9 col=0 steps=0 return=0"})
    with pytest.raises(TypeError):
        env.reset(3)  # keyword-only, as in Gymnasium
    env.close()
    assert env.unwrapped is env and env.render() is None
    assert repr(env) == "<ltt.Env gridworld:table>"


def test_the_view_defaults_to_the_domains_and_features_are_named():
    assert ltt.make("pacman").view == "custom"
    assert ltt.make("mountain-car").view == "tiles"
    assert ltt.make("pacman").feature_names[0] == "safety_d0"
    assert ltt.make("gridworld", features="coords").feature_names[:2] == ["up.row", "up.col"]
    assert ltt.make("gridworld", features="table").feature_names[1] == "r0c0.right"
    assert ltt.make("mountain-car").feature_names[5] == "f5"


def test_an_illegal_action_names_the_legal_ones():
    env = ltt.make("pacman")
    _, info = env.reset(seed=1)
    assert info["legal_actions"] == [1, 3]
    with pytest.raises(ValueError, match=r"action 0 is not legal here \(legal: 1, 3\)"):
        env.step(0)
    with pytest.raises(ValueError, match="not legal"):
        env.step(-1)


def test_an_action_is_an_int_not_a_bool_and_any_int_is_a_value_error():
    env = ltt.make("pacman")
    _, info = env.reset(seed=1)
    assert info["legal_actions"] == [1, 3]
    # True == 1 in Python, but a bool is no action id
    with pytest.raises(ValueError, match=r"action True: a bool, not an action id \(legal here: 1, 3\)"):
        env.step(True)
    for big in (2**31, -2**31 - 1, 2**63, 10**30):
        with pytest.raises(ValueError, match=r"is not legal here \(legal: 1, 3\)"):
            env.step(big)
    with pytest.raises(ValueError, match=r"expected an integer action id"):
        env.step(1.0)
    with pytest.raises(ValueError, match=r"expected an integer action id"):
        env.step("1")
    # nothing moved, and a numpy integer is an action id like an int
    obs, reward, terminated, truncated, info = env.step(np.int64(1))
    assert info["steps"] == 1


def test_stepping_before_reset_or_after_the_end_asks_for_reset():
    env = ltt.make("gridworld", slip=0.0)
    with pytest.raises(ValueError, match=r"call reset\(\)"):
        env.step(0)
    env.load_state("row=1 col=9 steps=5 return=-5")
    _, reward, terminated, truncated, info = env.step(0)  # up, onto the goal
    assert (reward, terminated, truncated) == (100.0, True, False)
    assert info["score"] == 95.0 and info["steps"] == 6
    with pytest.raises(ValueError, match=r"episode is over: call reset\(\)"):
        env.step(0)
    _, info = env.reset()
    assert info["steps"] == 0


def test_truncation_at_the_limit_of_every_domain():
    grid = ltt.make("gridworld", slip=0.0, state="row=9 col=0 steps=99 return=-99")
    _, reward, terminated, truncated, info = grid.step(3)  # left: a bump into the border
    assert (reward, terminated, truncated, info["steps"]) == (-1.0, False, True, 100)

    # a random policy never gets the car up the hill in 500 steps
    car = ltt.make("mountain-car")
    _, info = car.reset(seed=4)
    rng = np.random.default_rng(4)
    steps = 0
    while True:
        _, reward, terminated, truncated, info = car.step(random_action(info, rng))
        steps += 1
        if terminated or truncated:
            break
    assert (steps, truncated, terminated, info["score"]) == (500, True, False, -500.0)
    assert car.episode_limit == 500

    pacman = ltt.make("pacman")
    pacman.reset()
    late = with_field(with_field(pacman.state_string(), 1, "1999"), 3, "1999")
    pacman = ltt.make("pacman", state=late)
    _, info = pacman.observe()
    _, _, terminated, truncated, info = pacman.step(info["legal_actions"][0])
    assert (terminated, truncated, info["steps"]) == (False, True, pacman.episode_limit)


def test_a_capture_terminates_pacman():
    env = ltt.make("pacman")
    rng = np.random.default_rng(1)
    _, info = env.reset(seed=1)
    while True:
        _, _, terminated, truncated, info = env.step(random_action(info, rng))
        if terminated or truncated:
            break
    assert terminated and not truncated and info["steps"] < 2000


def trajectory(env, seed, actions=40):
    """The states of one episode under a fixed action sequence (reset with `seed`)."""
    _, info = env.reset(seed=seed) if seed is not None else env.reset()
    states = [env.state_string()]
    for k in range(actions):
        legal = info["legal_actions"]
        _, _, terminated, truncated, info = env.step(legal[k % len(legal)])
        states.append(env.state_string())
        if terminated or truncated:
            break
    return states


@pytest.mark.parametrize("domain", ["pacman", "gridworld"])
def test_reset_seeding_is_deterministic(domain):
    params = {"slip": 0.5} if domain == "gridworld" else {}
    a, b = ltt.make(domain, **params), ltt.make(domain, **params)
    assert trajectory(a, 7, 200) == trajectory(b, 7, 200)
    assert trajectory(a, 7, 200) != trajectory(a, 8, 200)
    # reset() without a seed continues the sequence: episode 1 of seed 7 ...
    first, second = trajectory(a, 7, 200), trajectory(a, None, 200)
    assert second != first
    assert trajectory(b, 7, 200) == first and trajectory(b, None, 200) == second
    # ... and make's seed starts it, 1 when not given
    assert trajectory(ltt.make(domain, seed=7, **params), None, 200) == first
    assert trajectory(ltt.make(domain, **params), None, 200) == trajectory(
        ltt.make(domain, seed=1, **params), None, 200)


@pytest.mark.parametrize("domain,params", [("pacman", {}), ("mountain-car", {}),
                                           ("gridworld", {"slip": 0.4})])
def test_state_strings_round_trip(domain, params):
    env = ltt.make(domain, **params)
    rng = np.random.default_rng(3)
    _, info = env.reset(seed=3)
    for _ in range(25):
        _, _, terminated, truncated, info = env.step(random_action(info, rng))
        assert not (terminated or truncated)
    saved = env.state_string()
    copy = ltt.make(domain, state=saved, seed=9, **params)
    assert copy.state_string() == saved
    obs, copy_info = copy.observe()
    np.testing.assert_array_equal(obs, env.observe()[0])
    assert copy_info["score"] == info["score"] and copy_info["steps"] == info["steps"]
    # the same state and seed: the same future
    twin = ltt.make(domain, state=saved, seed=9, **params)
    for _ in range(20):
        action = random_action(copy.observe()[1], rng)
        out_a, out_b = copy.step(action), twin.step(action)
        np.testing.assert_array_equal(out_a[0], out_b[0])
        assert out_a[1:4] == out_b[1:4]
        assert copy.state_string() == twin.state_string()
        if out_a[2] or out_a[3]:
            break
    # reset goes back to a fresh episode
    copy.reset()
    fresh = ltt.make(domain, **params)
    fresh.reset()
    assert copy.state_string() == fresh.state_string() != saved
    assert copy.observe()[1]["steps"] == 0


def test_describe_says_the_state_in_words():
    car = ltt.make("mountain-car")
    car.reset()
    assert car.describe() == "x=-0.5 v=0"
    grid = ltt.make("gridworld")
    grid.reset()
    assert grid.describe() == "9,0"
    pacman = ltt.make("pacman")
    pacman.reset(seed=1)
    assert pacman.describe() == pacman.state_string()
    assert pacman.describe().count(",") == 27


def test_bad_names_views_params_and_states_raise_value_error():
    with pytest.raises(ValueError, match="pacmn"):
        ltt.make("pacmn")
    with pytest.raises(ValueError, match=r"no feature view 'tile' \(expected table or coords\)"):
        ltt.make("gridworld", features="tile")
    with pytest.raises(ValueError, match="depth or custom"):
        ltt.make("pacman", features="tiles")
    with pytest.raises(ValueError, match="slip=2: expected a number in 0..1"):
        ltt.make("gridworld", slip=2)
    with pytest.raises(ValueError, match="unknown parameter 'slp'"):
        ltt.make("gridworld", slp=0.1)
    with pytest.raises(ValueError, match=r"field x='0.9': expected a number in \[-1.2, 0.6\]"):
        ltt.make("mountain-car", state="x=0.9 v=0 steps=0")
    with pytest.raises(ValueError, match=r"\(3, 4\) is a wall"):
        ltt.make("gridworld", state="row=3 col=4 steps=0 return=0")
    with pytest.raises(ValueError, match="state string"):
        ltt.make("pacman", state="1,2,3")
