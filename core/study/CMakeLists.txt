# A study's plan: the parameters, conditions and orders, and what a run records. Nothing here
# builds an arm, so nothing here links Simbody.
add_library(acrl_study_plan STATIC parameters.cc learner_config.cc conditions.cc step_record.cc
            metrics.cc randomizer.cc participant_code.cc study_workflow.cc)
target_link_libraries(acrl_study_plan PUBLIC acrl_options acrl_learning acrl_task acrl_robot
                      acrl_signals acrl_random acrl_io)
# the defaults of sessions people watch (the studio's): the Simbody arm unless a file says otherwise
target_sources(acrl_study_plan PRIVATE live_parameters.cc)

# Runs: they build their arm through core/robot's factory, which links Simbody.
add_library(acrl_study STATIC run.cc simulated_participant.cc)
target_link_libraries(acrl_study PUBLIC acrl_study_plan acrl_arm_factory acrl_human)
