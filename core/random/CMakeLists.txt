add_library(acrl_random STATIC rng.cc)
target_link_libraries(acrl_random PUBLIC acrl_options)
