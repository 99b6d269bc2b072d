# topologies: JSON formats (robots, hardware parameters, boards, platforms, mappings, experiments,
# sweeps), their strict loading and validation, routing and generated mappings.
add_library(tsim_topologies
  src/parameter_file.cpp
  src/cpu_parameters.cpp
  src/input_error.cpp
  src/json_reader.cpp
  src/link_parameters.cpp
  src/location.cpp
  src/link_end.cpp
  src/link_usage.cpp
  src/board.cpp
  src/platform.cpp
  src/link_graph.cpp
  src/routing.cpp
  src/task.cpp
  src/mapping.cpp
  src/experiment.cpp
  src/document_kind.cpp
  src/platform_network.cpp
  src/experiment_runner.cpp
  src/sequential_baseline.cpp
  src/robot_json.cpp
  src/trajectory_file.cpp
  src/sweep.cpp
  src/sweep_table.cpp
  src/sweep_engine.cpp
)
target_include_directories(tsim_topologies PUBLIC include)
target_link_libraries(tsim_topologies PUBLIC tsim_dynamics tsim_sim nlohmann_json::nlohmann_json fmt::fmt)
# The sweep engine runs its runs on worker threads.
find_package(Threads REQUIRED)
target_link_libraries(tsim_topologies PUBLIC Threads::Threads)
