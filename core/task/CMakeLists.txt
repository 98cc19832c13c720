add_library(acrl_task STATIC trajectory.cc reward.cc mirror_task.cc)
target_link_libraries(acrl_task PUBLIC acrl_options acrl_robot)
