add_library(acrl_stats STATIC descriptive.cc roc.cc)
target_link_libraries(acrl_stats PUBLIC acrl_options)
