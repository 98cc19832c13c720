# Power analysis by simulation (docs/design.md section 4, Power analysis): whole studies of
# simulated participants, tested as the report tests them. Plain C++.
add_library(acrl_power STATIC power_design.cc replication.cc power_curve.cc power_task.cc)
target_link_libraries(acrl_power PUBLIC acrl_options acrl_study acrl_stats acrl_io Threads::Threads)
