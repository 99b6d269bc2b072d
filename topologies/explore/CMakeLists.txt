# topologies/explore: the design space of a variant on a platform (folded placements, buffering,
# C004 connections), every candidate simulated, and its Pareto front (issue 12; `tsim explore`
# comes later).
add_library(tsim_explore src/design_space.cpp)
target_include_directories(tsim_explore PUBLIC include)
target_link_libraries(tsim_explore PUBLIC tsim_runner)
find_package(Threads REQUIRED)
target_link_libraries(tsim_explore PRIVATE Threads::Threads)
