# The human model (docs/design.md section 3.8, The human model): simulated participants' control
# and feedback, each effect its own piece, and the populations they are drawn from. Pure C++.
add_library(acrl_human STATIC parameter_table.cc population.cc builtin_populations.cc
            reaction_delay.cc fatigue.cc artefacts.cc dual_task.cc human_control.cc
            press_rate.cc judged_steps.cc press_balance.cc human_trainer.cc)
target_link_libraries(acrl_human PUBLIC acrl_options acrl_signals acrl_task acrl_random acrl_io)
