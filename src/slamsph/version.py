"""The code a result came from: the package version and, in a git checkout, its commit."""

from __future__ import annotations

import subprocess
from pathlib import Path

from . import __version__


def code_version() -> dict:
    """{'slamsph', 'git_commit', 'git_branch', 'git_dirty'} of the installed source (the git
    fields None outside a checkout, or without git)."""
    here = Path(__file__).resolve().parent
    info = {"slamsph": __version__, "git_commit": None, "git_dirty": None, "git_branch": None}
    try:
        def git(*a):
            return subprocess.run(["git", *a], cwd=here, capture_output=True, text=True, timeout=10,
                                  check=True).stdout.strip()
        info["git_commit"] = git("rev-parse", "HEAD")
        info["git_branch"] = git("rev-parse", "--abbrev-ref", "HEAD")
        info["git_dirty"] = bool(git("status", "--porcelain", "--untracked-files=no"))
    except Exception:
        pass
    return info


def short(info: dict | None) -> str:
    """'abc1234' (+'-dirty') of a code_version() dict; 'not recorded' for None."""
    if not info:
        return "not recorded"
    c = info.get("git_commit")
    if not c:
        return f"slamsph {info.get('slamsph')}"
    return c[:7] + ("-dirty" if info.get("git_dirty") else "")
