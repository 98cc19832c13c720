acrl_add_test(test_analysis SOURCES test_analysis.cc LIBS acrl_analysis LABELS analysis)
acrl_add_test(test_reaction_delay SOURCES test_reaction_delay.cc LIBS acrl_analysis acrl_human
              LABELS analysis)
acrl_add_test(test_participant_fit SOURCES test_participant_fit.cc LIBS acrl_analysis acrl_human
              LABELS analysis)
