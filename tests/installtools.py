"""Shared by the slow install tests (test_wheel, test_plugin): copying the checkout and running commands.

Both build wheels from a copy of the working tree (so that a build leaves nothing in it) and run
commands whose failure must show their output.
"""

import shutil
import subprocess

#: what a wheel build must not see (the build runs on a copy of the working tree)
IGNORE = shutil.ignore_patterns(".git", ".venv", "build", "dist", "*.egg-info", "__pycache__", ".pytest_cache",
                                ".hypothesis", "out", ".ipynb_checkpoints", "site")


def run(cmd, *, cwd, env=None, timeout=900, check=True):
    """Run ``cmd``; with ``check`` a non-zero exit fails the test showing the tail of stdout and stderr."""
    res = subprocess.run([str(c) for c in cmd], cwd=cwd, env=env, capture_output=True, text=True, timeout=timeout)
    if check and res.returncode != 0:
        raise AssertionError(f"{' '.join(map(str, cmd))} exited {res.returncode}\nstdout:\n{res.stdout[-3000:]}\n"
                             f"stderr:\n{res.stderr[-3000:]}")
    return res
