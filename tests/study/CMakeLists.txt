acrl_add_test(test_parameters SOURCES test_parameters.cc LIBS acrl_study LABELS core)
acrl_add_test(test_run SOURCES test_run.cc LIBS acrl_study LABELS core)
acrl_add_test(test_metrics SOURCES test_metrics.cc LIBS acrl_study LABELS core)
acrl_add_test(test_learning SOURCES test_learning.cc LIBS acrl_study acrl_stats LABELS "core;learning")
