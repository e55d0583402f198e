# The gyrocomp server: an export-file library, a gRPC-free engine, the gRPC
# service layer and the gyrocomp-server executable.
add_subdirectory(export)  # gyrocomp_export
add_subdirectory(engine)  # gyrocomp_engine
