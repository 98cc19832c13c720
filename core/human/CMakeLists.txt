# The human model (docs/design.md section 7, The human model): simulated participants' control
# and feedback, and the populations they are drawn from. Pure C++.
add_library(acrl_human STATIC parameter_table.cc population.cc builtin_populations.cc)
target_link_libraries(acrl_human PUBLIC acrl_options acrl_signals acrl_task acrl_random acrl_io)
