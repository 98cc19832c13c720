acrl_add_test(test_population SOURCES test_population.cc LIBS acrl_human LABELS core)
acrl_add_test(test_human_control SOURCES test_human_control.cc LIBS acrl_human LABELS core)
acrl_add_test(test_human_feedback SOURCES test_human_feedback.cc LIBS acrl_human LABELS core)
