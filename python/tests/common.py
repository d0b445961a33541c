"""What the Python tests share: where the sources, the command and a scratch directory are.

ctest sets HYDRORIDE_SOURCE_DIR, HYDRORIDE_BINARY (the `hydroride` command), HYDRORIDE_SCRATCH
and PYTHONPATH (build/python); run by hand, the defaults assume the build is in build/.
"""
import atexit
import json
import math
import os
import shutil
import struct
import subprocess
import sys

SOURCE = os.environ.get("HYDRORIDE_SOURCE_DIR",
                        os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..")))
BINARY = os.environ.get("HYDRORIDE_BINARY", os.path.join(SOURCE, "build", "app", "hydroride"))
sys.path.insert(0, os.path.join(SOURCE, "build", "python"))

import hydroride  # noqa: E402  (after the path above, for a run by hand)


def source(*parts):
    return os.path.join(SOURCE, *parts)


def scratch(name):
    """A fresh directory of this test's own (per process, so parallel runs do not meet),
    removed when the process ends."""
    base = os.environ.get("HYDRORIDE_SCRATCH", os.path.join(SOURCE, "build", "python", "scratch"))
    path = os.path.join(base, "%s_%d" % (name, os.getpid()))
    os.makedirs(path, exist_ok=True)
    atexit.register(shutil.rmtree, path, True)
    return path


def cli(*args, check=True):
    """Runs the `hydroride` command; returns the CompletedProcess (text)."""
    done = subprocess.run([BINARY, *args], capture_output=True, text=True, cwd=SOURCE)
    if check and done.returncode != 0:
        raise AssertionError("hydroride %s failed (%d): %s" % (" ".join(args), done.returncode, done.stderr))
    return done


def cli_error(*args):
    """The one-line message of a command that must fail with exit code 2."""
    done = cli(*args, check=False)
    assert done.returncode == 2, "expected exit code 2, got %d: %s" % (done.returncode, done.stderr)
    prefix = "hydroride: error: "
    line = done.stderr.strip().splitlines()[-1]
    assert line.startswith(prefix), line
    return line[len(prefix):]


def bits(value):
    """The IEEE bits of a double (NaN payloads aside, equal bits mean the same number)."""
    return struct.pack("<d", float(value))


def same_bits(a, b):
    a, b = float(a), float(b)
    if math.isnan(a) and math.isnan(b):
        return True
    return bits(a) == bits(b)


def read_json(path):
    with open(path) as f:
        return json.load(f)


def set_args(sets):
    """A sets dict as the command line's --set arguments (repr: the shortest exact text)."""
    out = []
    for key, value in sets.items():
        out += ["--set", "%s=%s" % (key, value if isinstance(value, str) else repr(value))]
    return out
