"""Where a generated table came from: the machine, its load, the commit.

Shared by the scripts that write measurements into docs/ (each names the
commit and machine it ran on, DEVELOPERS' "claims no larger than the
evidence"). A script in scripts/ imports it with

    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "lib"))
    import provenance
"""
import os
import platform
import subprocess

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def cpu_model():
    """The processor's model name, from /proc/cpuinfo where there is one."""
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine() or "unknown CPU"


def load_average():
    """The 1, 5 and 15 minute load averages, as /proc/loadavg prints them."""
    return " ".join(f"{x:.2f}" for x in os.getloadavg())


def git(*args):
    """git's output in the repository, stripped; '' when git fails or is missing."""
    try:
        return subprocess.run(["git", "-C", ROOT, *args], capture_output=True, text=True,
                              check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return ""


def changed(*pathspecs):
    """True when tracked files differ from HEAD (within the pathspecs, if given)."""
    spec = ["--", *pathspecs] if pathspecs else []
    return git("status", "--porcelain", "--untracked-files=no", *spec) != ""


def shown(path):
    """A path under the repository relative to it, any other absolute."""
    p = os.path.abspath(path)
    return os.path.relpath(p, ROOT) if p.startswith(ROOT + os.sep) else p
