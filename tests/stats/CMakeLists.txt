foreach(name descriptive roc chi_square ranks friedman wilcoxon holm pairwise condition_table
             student_t spearman)
  acrl_add_test(test_${name} SOURCES test_${name}.cc LIBS acrl_stats LABELS core)
endforeach()
