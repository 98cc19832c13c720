acrl_add_test(test_analysis SOURCES test_analysis.cc LIBS acrl_analysis LABELS analysis)
acrl_add_test(test_reaction_delay SOURCES test_reaction_delay.cc LIBS acrl_analysis
              LABELS analysis)
