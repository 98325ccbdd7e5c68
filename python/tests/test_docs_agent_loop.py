"""docs/python.md's complete agent loop runs as it stands (the block is executed as written),
so the documentation shows working code over the fixed-shape, masked environment."""

import os
import pathlib
import re

import numpy as np

DOCS = pathlib.Path(os.environ["LTT_SOURCE_DIR"]) / "docs" / "python.md"


def agent_loop_code():
    text = DOCS.read_text()
    section = text[text.index("### A complete agent loop"):]
    return re.search(r"```python\n(.*?)```", section, re.S).group(1)


def test_the_documented_agent_loop_runs_and_only_takes_legal_actions(capsys):
    code = agent_loop_code()
    assert "action_mask" in code and "action_space.sample(mask)" in code
    scope = {}
    exec(compile(code, str(DOCS), "exec"), scope)  # an illegal action would raise ValueError
    assert len(scope["scores"]) == 30 and np.isfinite(scope["w"]).all() and scope["w"].any()
    assert capsys.readouterr().out.startswith("first 10 episodes ")
