add_library(acrl_study STATIC parameters.cc conditions.cc step_record.cc metrics.cc run.cc
            randomizer.cc participant_code.cc simulated_participant.cc study_workflow.cc)
target_link_libraries(acrl_study PUBLIC acrl_options acrl_learning acrl_task acrl_robot acrl_robot_simbody
                      acrl_signals acrl_random acrl_io)
# the defaults of sessions people watch (the studio's): the Simbody arm unless a file says otherwise
target_sources(acrl_study PRIVATE live_parameters.cc)
