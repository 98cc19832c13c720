acrl_add_test(test_session SOURCES test_session.cc LIBS acrl_session LABELS core)
acrl_add_test(test_step_thread SOURCES test_step_thread.cc LIBS acrl_session LABELS core)
acrl_add_test(test_feedback_budget SOURCES test_feedback_budget.cc LIBS acrl_session LABELS core)
acrl_add_test(test_agent_intent SOURCES test_agent_intent.cc LIBS acrl_session LABELS core)
