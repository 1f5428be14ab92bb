"""The Python session of docs/python.md runs as written on a fresh run."""

import contextlib
import io
import os
import re

import matplotlib

matplotlib.use("Agg")


def test_python_session_of_the_docs_runs(repo, transport_dir, tmp_path):
    text = (repo / "docs" / "python.md").read_text()
    session = text.split("## A session", 1)[1]
    code = re.search(r"```python\n(.*?)```", session, re.S).group(1)
    assert len(code.strip().splitlines()) == 10
    # the docs' run folder out/water is the test's transport run
    (tmp_path / "out").mkdir()
    os.symlink(transport_dir, tmp_path / "out" / "water")
    out = io.StringIO()
    cwd = os.getcwd()
    os.chdir(tmp_path)
    try:
        with contextlib.redirect_stdout(out):
            exec(compile(code, "docs/python.md", "exec"), {})
    finally:
        os.chdir(cwd)
    printed = out.getvalue().splitlines()
    assert printed[0].endswith(" d*sqrt(g*d)")
    assert "'u_dem': 'sqrt(g*d)'" in printed[2]
    assert printed[-1].endswith("plots_py/flux_convergence.png')]")
