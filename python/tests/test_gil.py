"""make_vec releases the GIL while its environments step: Python keeps running beside it."""

import threading

import numpy as np

import ltt


def test_a_python_thread_runs_while_a_big_batch_steps():
    """A second Python thread keeps reading info["steps"] while the main thread steps a
    batch big enough that one step() takes milliseconds. step() writes that buffer in place,
    environment by environment: the first step after reset() turns every 0 into a 1. A
    snapshot holding both 0s and 1s was therefore taken by Python code running while the C++
    step was half done, which the GIL forbids unless step() releases it. With the GIL held,
    the thread could only run before the step starts or after it ends, and would see all 0s
    or all 1s; how busy the machine is changes only how many snapshots it takes."""
    n = 4096  # the most one vector environment holds
    vec = ltt.make_vec("pacman", n=n, threads=1, seed=3)
    _, info = vec.reset()
    steps = info["steps"]  # a view of the C++ buffer, refreshed in place by every step
    actions = np.argmax(info["action_mask"], axis=1)  # the first legal id of each start
    stepping = threading.Event()
    done = threading.Event()
    seen = {"snapshots": 0, "half_done": 0}

    def watch():
        while not done.is_set():
            if stepping.is_set():
                # tobytes() copies under the GIL (numpy's own loops may release it mid-read)
                snapshot = np.frombuffer(steps.tobytes(), np.int32)
                ones = int(np.count_nonzero(snapshot == 1))
                seen["snapshots"] += 1
                if 0 < ones < n:
                    seen["half_done"] += 1

    watcher = threading.Thread(target=watch)
    watcher.start()
    try:
        for _ in range(10):
            vec.reset()  # every environment at step 0 (the start states are the same)
            assert not steps.any()
            stepping.set()
            vec.step(actions)
            stepping.clear()
            assert (steps == 1).all()  # no Pac-Man episode ends on its first step
    finally:
        done.set()
        watcher.join()
    assert seen["half_done"] >= 10, (
        f"a Python thread saw the step half done in {seen['half_done']} of its "
        f"{seen['snapshots']} snapshots: is the GIL still released while make_vec steps?")
