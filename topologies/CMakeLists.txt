# topologies: from JSON files to runs on the simulated network. formats <- network <- runner;
# sweep depends on formats only (the run function is passed in by the tool).
add_subdirectory(formats)
add_subdirectory(network)
add_subdirectory(runner)
add_subdirectory(sweep)
add_subdirectory(explore)
