add_library(acrl_batch STATIC batch_plan.cc batch_summary.cc batch_runner.cc)
target_link_libraries(acrl_batch PUBLIC acrl_options acrl_study acrl_stats acrl_io Threads::Threads)
