tsim_add_test(test_sim
  SOURCES kernel_test.cpp event_queue_test.cpp frame_pool_test.cpp channel_test.cpp channel_array_test.cpp transputer_test.cpp trace_test.cpp
          commstime_test.cpp
  LIBS tsim_programs tsim_formats nlohmann_json::nlohmann_json)

tsim_add_test(test_link
  SOURCES link_test.cpp link_parameters_test.cpp link_network_test.cpp pingpong_test.cpp
  LIBS tsim_runner tsim_sweep tsim_programs)

tsim_add_test(test_cpu_parameters
  SOURCES cpu_parameters_test.cpp
  LIBS tsim_runner tsim_sweep tsim_programs)
