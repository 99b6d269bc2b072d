tsim_add_test(test_topologies
  SOURCES json_reader_test.cpp board_test.cpp platform_test.cpp generated_platform_test.cpp generated_boards_test.cpp routing_test.cpp
          crossbar_assignment_test.cpp period_bound_test.cpp steady_state_test.cpp settling_test.cpp design_space_test.cpp split_layout_test.cpp explore_search_test.cpp hand_ladder_test.cpp mapping_test.cpp
          task_priority_test.cpp task_spawn_order_test.cpp experiment_test.cpp runner_test.cpp wavefront_test.cpp breakdown_test.cpp task_code_test.cpp loop_kernel_test.cpp
          trace_window_test.cpp implementation_test.cpp transport_memory_test.cpp
          csv_trajectory_run_test.cpp
  LIBS tsim_runner tsim_sweep tsim_programs tsim_explore)
tsim_add_test(test_algorithms
  SOURCES algorithm_run_test.cpp
  LIBS tsim_runner tsim_programs)
