acrl_add_test(test_wilson SOURCES test_wilson.cc LIBS acrl_stats LABELS core)
acrl_add_test(test_power SOURCES test_power.cc LIBS acrl_power LABELS core)
