add_library(acrl_signals STATIC simulated_emg.cc scripted_control.cc scripted_feedback.cc
            simulated_trainer.cc script_files.cc)
target_link_libraries(acrl_signals PUBLIC acrl_options acrl_random acrl_task acrl_io)
