acrl_add_test(test_session SOURCES test_session.cc LIBS acrl_session LABELS core)
