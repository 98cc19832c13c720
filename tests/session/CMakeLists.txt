acrl_add_test(test_session SOURCES test_session.cc LIBS acrl_session LABELS core)
acrl_add_test(test_step_thread SOURCES test_step_thread.cc LIBS acrl_session LABELS core)
