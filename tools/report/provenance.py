"""Where a report's numbers came from: versions, machine, seeds, step timings."""

import os
import platform
import subprocess


def _run(args, cwd=None):
    try:
        return subprocess.run(args, cwd=cwd, capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def _package_version(name):
    return _run(["dpkg-query", "-W", "-f=${Version}", name])


def _cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def collect(slipsim, root, seed):
    """Returns (label, value) rows."""
    commit = _run(["git", "rev-parse", "--short", "HEAD"], cwd=root)
    dirty = _run(["git", "status", "--porcelain"], cwd=root)
    rows = [
        ("slipsim", _run([slipsim, "--version"])),
        ("git commit", commit + (" (with uncommitted changes)" if dirty and dirty != "unknown" else "")),
        ("seed", str(seed)),
        ("machine", f"{_cpu_model()}, {os.cpu_count()} cores, {platform.system()} {platform.release()}"),
    ]
    for pkg in ["libbullet-dev", "libtorch-dev", "libhdf5-dev", "libassimp-dev", "liburdfdom-dev",
                "libegl-mesa0", "libimgui-dev"]:
        rows.append((pkg, _package_version(pkg)))
    return rows


def step_seconds(results):
    """Seconds each pipeline step took in its latest run (reused steps keep their earlier time)."""
    stamps = os.path.join(results, ".stamps")
    rows = []
    if not os.path.isdir(stamps):
        return rows
    for name in ["models", "gridsearch", "collect", "train", "analyze", "calibrate", "evaluate", "dynamic",
                 "strips"]:
        path = os.path.join(stamps, name + ".seconds")
        if os.path.exists(path):
            with open(path) as f:
                rows.append((name, int(f.read().strip())))
    return rows
