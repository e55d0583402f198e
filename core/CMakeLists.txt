# core: numerics, and beneath them base (what the whole tree shares). No gRPC,
# no SQLite.
add_subdirectory(base)     # gyrocomp_base: status macros, file I/O, SHA-256
add_subdirectory(data)     # gyrocomp_data: records, CSV, preprocessing, features
add_subdirectory(nn)       # gyrocomp_nn: the fully-connected network
add_subdirectory(metrics)  # gyrocomp_metrics: std, Allan deviation, stability
add_subdirectory(model)    # gyrocomp_model: Model, compensator, codec
add_subdirectory(train)    # gyrocomp_train: trainers, recipes, fit, sweep
add_subdirectory(live)     # gyrocomp_live: the live path (checks, guard, gaps, compensation)
add_subdirectory(plot)     # gyrocomp_plot: SVG figures for reports

add_library(gyrocomp_core INTERFACE)
target_link_libraries(gyrocomp_core INTERFACE
  gyrocomp_base gyrocomp_data gyrocomp_nn gyrocomp_metrics gyrocomp_model gyrocomp_train gyrocomp_live)
