# Peer comparison (README.md): the shared data files and gyrocomp's side.
# The peers themselves (FANN, PyTorch, scikit-learn) are built or run by
# run_peers.sh, which needs libfann-dev, python3-torch and python3-sklearn.
add_library(gyrocomp_peer_files STATIC peer_files.cc)
target_link_libraries(gyrocomp_peer_files PUBLIC gyrocomp_train absl::strings)
target_include_directories(gyrocomp_peer_files PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(gyrocomp_peer_files PRIVATE ${GYROCOMP_WARNINGS})

foreach(tool peer-data peer-train)
  string(REPLACE "-" "_" stem ${tool})
  add_executable(gyrocomp-${tool} ${stem}_main.cc)
  target_link_libraries(gyrocomp-${tool} PRIVATE gyrocomp_peer_files gyrocomp_nn CLI11::CLI11)
  target_compile_options(gyrocomp-${tool} PRIVATE ${GYROCOMP_WARNINGS})
endforeach()
