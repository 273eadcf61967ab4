# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
"""Runs one benchmark process under a time limit and a memory limit, and measures it.

The process gets its own session; when it passes a limit, that session (the process and
anything it started) is killed, nothing else. Peak memory is the child's own maximum
resident set (wait4's ru_maxrss), polled as VmRSS while it runs to enforce the limit.
"""
import os
import signal
import subprocess
import time
from dataclasses import dataclass

POLL_S = 0.2


@dataclass
class Outcome:
    status: str  # "ok", "failed", "time limit" or "memory limit"
    seconds: float
    peak_rss_bytes: int
    returncode: int
    log: str  # the last lines of its output


def _rss(pid):
    try:
        with open("/proc/%d/status" % pid) as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    return 0


def _tail(path, lines=15):
    with open(path, errors="replace") as f:
        content = [line.rstrip() for line in f if "DeprecationWarning" not in line
                   and "GetDimensions(" not in line]
    return "\n".join(content[-lines:])


def supervise(command, log_path, time_limit_s, memory_limit_bytes, env=None):
    """Runs `command`, its output going to log_path; returns an Outcome."""
    with open(log_path, "w") as log:
        process = subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT, env=env,
                                   start_new_session=True)
    start, stopped, peak = time.monotonic(), None, 0
    while True:
        pid, status, usage = os.wait4(process.pid, os.WNOHANG)
        if pid:
            break
        peak = max(peak, _rss(process.pid))
        if stopped is None:
            if time.monotonic() - start > time_limit_s:
                stopped = "time limit"
            elif peak > memory_limit_bytes:
                stopped = "memory limit"
            if stopped:
                os.killpg(process.pid, signal.SIGKILL)
        time.sleep(POLL_S)
    process.returncode = os.waitstatus_to_exitcode(status)
    seconds = time.monotonic() - start
    peak = max(peak, usage.ru_maxrss * 1024)
    outcome = stopped or ("ok" if process.returncode == 0 else "failed")
    return Outcome(outcome, seconds, peak, process.returncode, _tail(log_path))
