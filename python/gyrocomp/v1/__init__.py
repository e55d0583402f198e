"""gyrocomp.v1: the protocol's generated stubs (*_pb2, *_pb2_grpc).

They are generated from proto/gyrocomp/v1/*.proto when the package is built
(setup.py) and never committed.
"""
