acrl_add_test(test_analysis SOURCES test_analysis.cc LIBS acrl_analysis LABELS analysis)
