acrl_add_test(test_trajectory SOURCES test_trajectory.cc LIBS acrl_task LABELS core)
acrl_add_test(test_mirror_task SOURCES test_mirror_task.cc LIBS acrl_task LABELS core)
acrl_add_test(test_reward SOURCES test_reward.cc LIBS acrl_task LABELS core)
