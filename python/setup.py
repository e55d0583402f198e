"""Builds the gyrocomp package, generating its gRPC stubs from the tree's proto/.

The stubs (gyrocomp/v1/*_pb2.py, *_pb2_grpc.py) are never committed: build_py
runs the protocol compiler on ../proto/gyrocomp/v1/*.proto into the build
directory, so an installed package always matches the protocol of the tree it
was built from. Compilers, first found wins:

  1. $GYROCOMP_PROTOC (default: protoc on PATH) with the gRPC plugin
     $GYROCOMP_GRPC_PYTHON_PLUGIN (default: grpc_python_plugin on PATH);
     Debian's protobuf-compiler and protobuf-compiler-grpc.
  2. grpc_tools.protoc (Debian's python3-grpc-tools, or the grpcio-tools wheel).

The proto root is $GYROCOMP_PROTO_DIR, else ../proto beside this file. The
version is CMake's project(VERSION) from ../CMakeLists.txt (the project's one
version), else $GYROCOMP_VERSION.
"""

import glob
import importlib.util
import os
import re
import shutil
import subprocess
import sys

from setuptools import setup
from setuptools.command.build_py import build_py

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


def proto_dir() -> str:
    path = os.environ.get("GYROCOMP_PROTO_DIR") or os.path.join(ROOT, "proto")
    if not glob.glob(os.path.join(path, "gyrocomp", "v1", "*.proto")):
        sys.exit(f"gyrocomp: no gyrocomp/v1/*.proto under {path} (set GYROCOMP_PROTO_DIR)")
    return path


def project_version() -> str:
    if os.environ.get("GYROCOMP_VERSION"):
        return os.environ["GYROCOMP_VERSION"]
    try:
        with open(os.path.join(ROOT, "CMakeLists.txt"), encoding="utf-8") as f:
            match = re.search(r"project\(\s*gyrocomp\s+VERSION\s+([0-9.]+)", f.read())
    except OSError:
        match = None
    if not match:
        sys.exit("gyrocomp: no project(gyrocomp VERSION x.y.z) in ../CMakeLists.txt "
                 "(set GYROCOMP_VERSION)")
    return match.group(1)


def protoc_command(root: str, out: str) -> list:
    """The compiler command line without the .proto files."""
    protoc = os.environ.get("GYROCOMP_PROTOC") or shutil.which("protoc")
    plugin = (os.environ.get("GYROCOMP_GRPC_PYTHON_PLUGIN") or
              shutil.which("grpc_python_plugin"))
    if protoc and plugin:
        return [protoc, f"-I{root}", f"--python_out={out}", f"--grpc_out={out}",
                f"--plugin=protoc-gen-grpc={plugin}"]
    if importlib.util.find_spec("grpc_tools") is None:
        sys.exit("gyrocomp: needs protoc and grpc_python_plugin (Debian: protobuf-compiler, "
                 "protobuf-compiler-grpc) or grpc_tools (python3-grpc-tools)")
    return [sys.executable, "-m", "grpc_tools.protoc", f"-I{root}", f"--python_out={out}",
            f"--grpc_python_out={out}"]


class BuildPyWithStubs(build_py):
    """build_py, then the stubs of every gyrocomp/v1 .proto into the build dir."""

    def run(self) -> None:
        super().run()
        root = proto_dir()
        protos = sorted(glob.glob(os.path.join(root, "gyrocomp", "v1", "*.proto")))
        command = protoc_command(root, self.build_lib) + protos
        self.announce("generating stubs: " + " ".join(command), level=2)
        subprocess.run(command, check=True)


setup(version=project_version(), cmdclass={"build_py": BuildPyWithStubs})
