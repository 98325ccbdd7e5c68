"""ltt: reinforcement-learning teachers that advise students under a budget.

The compiled core lives in ltt._ltt; this package re-exports it, with ltt.make (a Gymnasium
environment, python/ltt/_env.py), ltt.spaces (Box and Discrete for when gymnasium is not
installed), run_trial and load_store. Domains, learners and teachers are named as on the
command line and in experiment files (see ltt.describe()).
"""

from ltt._ltt import *  # noqa: F401,F403
from ltt._ltt import __version__  # noqa: F401
from ltt import spaces  # noqa: F401
from ltt._env import GYMNASIUM, Env, make  # noqa: F401
from ltt._trial import run_trial  # noqa: F401
from ltt._store import load_store  # noqa: F401
