add_library(acrl_stats STATIC
  descriptive.cc roc.cc
  ranks.cc sample_checks.cc chi_square.cc student_t.cc spearman.cc
  friedman.cc wilcoxon.cc holm.cc pairwise.cc condition_table.cc wilson.cc)
target_link_libraries(acrl_stats PUBLIC acrl_options)
