#!/usr/bin/python3
"""Installs the gyrocomp Python package the way docs/PYTHON.md says, then runs
its unittest tests (tests/python/*_test.py) with the installed copy.

  run_tests.py --source TREE --server PATH/gyrocomp-server --cli PATH/gyrocomp

Copies the tree's python/, proto/ and CMakeLists.txt into a temporary
directory (the build writes build/ and *.egg-info beside setup.py; the
source tree stays untouched), creates a venv with --system-site-packages
over Debian's python3-grpcio, python3-protobuf, python3-numpy, installs the
copy with `pip install --no-build-isolation --no-index` (which generates the
gRPC stubs), and runs the tests with that venv's python from outside the
tree, so `import gyrocomp` can only find the installed package. Exits with
the tests' status (non-zero when the install fails).
"""

import argparse
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))


def main() -> int:
    parser = argparse.ArgumentParser()
    parser.add_argument("--source", required=True)
    parser.add_argument("--server", required=True)
    parser.add_argument("--cli", required=True)
    args = parser.parse_args()
    source = os.path.realpath(args.source)

    with tempfile.TemporaryDirectory(prefix="gyrocomp-python-") as tmp:
        tree = os.path.join(tmp, "tree")
        ignore = shutil.ignore_patterns("build", "*.egg-info", "__pycache__", "*_pb2.py",
                                        "*_pb2_grpc.py")
        shutil.copytree(os.path.join(source, "python"), os.path.join(tree, "python"),
                        ignore=ignore)
        shutil.copytree(os.path.join(source, "proto"), os.path.join(tree, "proto"))
        shutil.copy(os.path.join(source, "CMakeLists.txt"), tree)

        venv = os.path.join(tmp, "venv")
        python = os.path.join(venv, "bin", "python")
        env = dict(os.environ, PIP_NO_CACHE_DIR="1", PIP_DISABLE_PIP_VERSION_CHECK="1")
        subprocess.run(["/usr/bin/python3", "-m", "venv", "--system-site-packages", venv],
                       check=True)
        subprocess.run([python, "-m", "pip", "install", "--no-build-isolation", "--no-index",
                        os.path.join(tree, "python")], check=True, env=env)

        env.update(GYROCOMP_SOURCE_DIR=source, GYROCOMP_SERVER=os.path.abspath(args.server),
                   GYROCOMP_CLI=os.path.abspath(args.cli),
                   GYROCOMP_EXAMPLES=os.path.join(source, "python", "examples"))
        tests = subprocess.run([python, "-m", "unittest", "discover", "-s", HERE, "-p",
                                "*_test.py", "-v"], cwd=tmp, env=env)
        return tests.returncode


if __name__ == "__main__":
    sys.exit(main())
