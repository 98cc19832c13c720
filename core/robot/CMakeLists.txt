# The built-in robot model: models/nao_arms.json compiled into the library, so that runs
# never depend on the working folder. Editing the JSON rebuilds it.
set(_model ${PROJECT_SOURCE_DIR}/models/nao_arms.json)
set(_embedded ${CMAKE_CURRENT_BINARY_DIR}/nao_arm_model_data.cc)
add_custom_command(OUTPUT ${_embedded}
  COMMAND ${CMAKE_COMMAND} -DIN=${_model} -DOUT=${_embedded} -DNAME=kNaoArmModelJson
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_model.cmake
  DEPENDS ${_model} ${CMAKE_CURRENT_SOURCE_DIR}/embed_model.cmake
  COMMENT "Embedding models/nao_arms.json")

add_library(acrl_robot STATIC kinematic_arm.cc arm_model.cc arm_kinematics.cc ${_embedded})
target_link_libraries(acrl_robot PUBLIC acrl_options acrl_io Eigen3::Eigen)

# The physics arm: Simbody, as SYSTEM includes so its headers never trip -Werror.
add_library(acrl_robot_simbody STATIC simbody_arm.cc)
target_link_libraries(acrl_robot_simbody PUBLIC acrl_robot PRIVATE ${Simbody_LIBRARIES})
target_include_directories(acrl_robot_simbody SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})

# The arm factory: what builds an arm by name links Simbody; what only reads parameters does not.
add_library(acrl_arm_factory STATIC arm_factory.cc)
target_link_libraries(acrl_arm_factory PUBLIC acrl_robot PRIVATE acrl_robot_simbody)
