acrl_add_test(test_descriptive SOURCES test_descriptive.cc LIBS acrl_stats LABELS core)
