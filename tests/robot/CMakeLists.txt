acrl_add_test(test_arm_model SOURCES test_arm_model.cc LIBS acrl_robot LABELS core)
acrl_add_test(test_simbody_arm SOURCES test_simbody_arm.cc LIBS acrl_robot_simbody LABELS "core;physics")
acrl_add_test(test_arm_factory SOURCES test_arm_factory.cc LIBS acrl_arm_factory
              LABELS "core;physics")
