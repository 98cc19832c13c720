acrl_add_test(test_descriptive SOURCES test_descriptive.cc LIBS acrl_stats LABELS core)
acrl_add_test(test_roc SOURCES test_roc.cc LIBS acrl_stats LABELS core)
