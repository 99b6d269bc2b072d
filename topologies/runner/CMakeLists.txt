# topologies/runner: runs an experiment's variants on the simulated network (transport, task
# processes, measurement, run report) and the sequential baseline.
add_library(tsim_runner
  src/experiment_runner.cpp
  src/breakdown.cpp
  src/check_row.cpp
  src/compute_checks.cpp
  src/formula.cpp
  src/library_torques.cpp
  src/measurement.cpp
  src/model_checks.cpp
  src/ops_cycles.cpp
  src/run_report.cpp
  src/period_bound.cpp
  src/report_cells.cpp
  src/run_report_writers.cpp
  src/sequential_baseline.cpp
  src/settling.cpp
  src/spawn_order.cpp
  src/stamps.cpp
  src/steady_state.cpp
  src/steady_window.cpp
  src/loop_kernel.cpp
  src/loop_kernel_parser.cpp
  src/task_code.cpp
  src/task_programs.cpp
  src/task_timing.cpp
  src/utilisation.cpp
)
target_include_directories(tsim_runner PUBLIC include)
target_link_libraries(tsim_runner PUBLIC tsim_network tsim_t805 PRIVATE tsim_programs)
