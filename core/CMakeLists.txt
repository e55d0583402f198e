# core: numerics only. No gRPC, no SQLite.
add_subdirectory(data)     # gyrocomp_data: records, CSV, preprocessing, features
add_subdirectory(nn)       # gyrocomp_nn: the fully-connected network
add_subdirectory(metrics)  # gyrocomp_metrics: std, Allan deviation, stability
add_subdirectory(model)    # gyrocomp_model: Model, compensator, codec
add_subdirectory(train)    # gyrocomp_train: trainers, recipes, fit, sweep
add_subdirectory(live)     # gyrocomp_live: the live path (checks, guard, gaps, compensation)

add_library(gyrocomp_core INTERFACE)
target_link_libraries(gyrocomp_core INTERFACE
  gyrocomp_data gyrocomp_nn gyrocomp_metrics gyrocomp_model gyrocomp_train gyrocomp_live)
