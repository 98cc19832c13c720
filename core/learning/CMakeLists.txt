add_library(acrl_learning STATIC tile_coder.cc actor_critic.cc divergence.cc)
target_link_libraries(acrl_learning PUBLIC acrl_options Eigen3::Eigen)
