# sim/t805: the hardware models: the T805 CPU and its scheduler, links, the C004 crossbar, the host
# adapter and the network of them, each a model over the kernel.
add_library(tsim_t805
  src/c004.cpp
  src/cost.cpp
  src/cpu_parameters.cpp
  src/link.cpp
  src/link_parameters.cpp
  src/network.cpp
  src/transputer.cpp
)
target_include_directories(tsim_t805 PUBLIC include)
target_link_libraries(tsim_t805 PUBLIC tsim_kernel)
