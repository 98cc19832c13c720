acrl_add_test(test_feedback SOURCES test_feedback.cc LIBS acrl_signals LABELS core)
acrl_add_test(test_control_sources SOURCES test_control_sources.cc LIBS acrl_signals LABELS core)
