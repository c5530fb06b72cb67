"""A child process that dies with its parent: Linux's parent-death signal (no orphaned worlds or
servers when a run is killed outright)."""

from __future__ import annotations

import signal


def kill_me_with_my_parent() -> None:
    """Ask the kernel for SIGKILL when this process's parent dies (Linux's PR_SET_PDEATHSIG;
    elsewhere nothing: the caller's own watch and shutdown remain)."""
    try:
        import ctypes  # Linux's libc only

        ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass
