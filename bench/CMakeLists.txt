# Google Benchmark programs. Each prints ratios measured in one run; run them from the release
# build: ./build/release/bench/scheduler_overhead_bench
add_executable(scheduler_overhead_bench scheduler_overhead_bench.cc)
target_link_libraries(scheduler_overhead_bench PRIVATE ohprl_testing benchmark::benchmark)

add_executable(sim_bench sim_bench.cc)
target_link_libraries(sim_bench PRIVATE ohprl_run ohprl_systems benchmark::benchmark)
target_compile_definitions(sim_bench PRIVATE OHPRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# a plain program: it interleaves its configurations in rounds and prints their ratios
add_executable(learner_bench learner_bench.cc)
target_link_libraries(learner_bench PRIVATE ohprl_run ohprl_systems)
target_compile_definitions(learner_bench PRIVATE OHPRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(safety_bench safety_bench.cc)
target_link_libraries(safety_bench PRIVATE ohprl_run ohprl_systems)
target_compile_definitions(safety_bench PRIVATE OHPRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# a plain program: checksummed against plain checkpoint writes and reads, interleaved
add_executable(checkpoint_bench checkpoint_bench.cc)
target_link_libraries(checkpoint_bench PRIVATE ohprl_nn)

# a plain program: camera settings interleaved in rounds (issue 19's acting cost)
add_executable(vision_bench vision_bench.cc)
target_link_libraries(vision_bench PRIVATE ohprl_run ohprl_systems)
target_compile_definitions(vision_bench PRIVATE OHPRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
