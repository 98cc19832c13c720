add_library(acrl_robot STATIC kinematic_arm.cc)
target_link_libraries(acrl_robot PUBLIC acrl_options)
