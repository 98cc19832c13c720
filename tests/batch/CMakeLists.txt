acrl_add_test(test_batch_plan SOURCES test_batch_plan.cc LIBS acrl_batch LABELS core)
acrl_add_test(test_batch_summary SOURCES test_batch_summary.cc LIBS acrl_batch LABELS core)
acrl_add_test(test_batch_runner SOURCES test_batch_runner.cc LIBS acrl_batch LABELS core)
