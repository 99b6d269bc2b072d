# topologies/sweep: sweep files, their lazy expansion into experiment edits, the table and the
# threaded engine (which runs a given run function; it does not know the runner).
add_library(tsim_sweep
  src/sweep.cpp
  src/sweep_engine.cpp
  src/sweep_systems.cpp
  src/sweep_parameters.cpp
  src/sweep_table.cpp
)
target_include_directories(tsim_sweep PUBLIC include)
target_link_libraries(tsim_sweep PUBLIC tsim_formats)
# The sweep engine runs its runs on worker threads.
find_package(Threads REQUIRED)
target_link_libraries(tsim_sweep PUBLIC Threads::Threads)
