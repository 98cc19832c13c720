acrl_add_test(test_tile_coder SOURCES test_tile_coder.cc LIBS acrl_learning LABELS core)
acrl_add_test(test_actor_critic SOURCES test_actor_critic.cc LIBS acrl_study_plan LABELS core)
acrl_add_test(test_divergence SOURCES test_divergence.cc LIBS acrl_study LABELS core)
