# Google Benchmark programs: built by default, run by hand (not in CI). See README, "Benchmarks".
add_executable(acrl-bench-core bench_core.cc)
target_link_libraries(acrl-bench-core PRIVATE acrl_options acrl_batch benchmark::benchmark)

add_executable(acrl-bench-render bench_render.cc)
target_link_libraries(acrl-bench-render PRIVATE acrl_options acrl_render benchmark::benchmark)

add_executable(acrl-bench-robot bench_robot.cc)
target_link_libraries(acrl-bench-robot PRIVATE acrl_options acrl_robot_simbody acrl_task acrl_random benchmark::benchmark)

add_executable(acrl-bench-emg bench_emg.cc)
target_link_libraries(acrl-bench-emg PRIVATE acrl_options acrl_emg benchmark::benchmark)
target_compile_definitions(acrl-bench-emg PRIVATE ACRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(acrl-bench-plots bench_plots.cc)
target_link_libraries(acrl-bench-plots PRIVATE acrl_options acrl_ui_live_plots benchmark::benchmark)
