# Google Benchmark programs: built by default, run by hand (not in CI). See README, "Benchmarks".
add_executable(acrl-bench-core bench_core.cc)
target_link_libraries(acrl-bench-core PRIVATE acrl_options acrl_batch benchmark::benchmark)

add_executable(acrl-bench-render bench_render.cc)
target_link_libraries(acrl-bench-render PRIVATE acrl_options acrl_render benchmark::benchmark)
