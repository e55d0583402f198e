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
tree, so `import gyrocomp` can only find the installed package. Does that
twice: with the stubs of Debian's protoc + grpc_python_plugin, then (no
protoc on PATH) with those of python3-grpc-tools, setup.py's fallback.
Exits non-zero when an install or a test fails.
"""

import argparse
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))


def install_and_test(tmp: str, tree: str, generator: str, env: dict) -> int:
    """A venv in tmp/venv-<generator>, the package installed into it, the tests run."""
    venv = os.path.join(tmp, "venv-" + generator)
    python = os.path.join(venv, "bin", "python")
    subprocess.run(["/usr/bin/python3", "-m", "venv", "--system-site-packages", venv],
                   check=True)
    install_env = dict(env)
    if generator == "grpc_tools":
        # No protoc on PATH: setup.py falls back to grpc_tools.protoc.
        install_env["PATH"] = os.path.join(venv, "bin")
    subprocess.run([python, "-m", "pip", "install", "--no-build-isolation", "--no-index",
                    os.path.join(tree, "python")], check=True, env=install_env)
    print(f"== tests with the stubs of {generator}", flush=True)
    return subprocess.run([python, "-m", "unittest", "discover", "-s", HERE, "-p", "*_test.py",
                           "-v"], cwd=tmp, env=env).returncode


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
        env = dict(os.environ, PIP_NO_CACHE_DIR="1", PIP_DISABLE_PIP_VERSION_CHECK="1",
                   GYROCOMP_SOURCE_DIR=source, GYROCOMP_SERVER=os.path.abspath(args.server),
                   GYROCOMP_CLI=os.path.abspath(args.cli),
                   GYROCOMP_EXAMPLES=os.path.join(source, "python", "examples"))
        failed = 0
        for generator in ("protoc", "grpc_tools"):
            failed += install_and_test(tmp, tree, generator, env) != 0
            # The next build starts from a clean copy.
            shutil.rmtree(os.path.join(tree, "python", "build"), ignore_errors=True)
        return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
