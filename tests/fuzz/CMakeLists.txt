# libFuzzer targets for the readers of the files users hand the application (README.md here),
# and for the Myo protocol (tests/device/fuzz_myo_protocol.cc). cmake/Fuzzing.cmake builds them
# with clang; each is a 10 s ctest fuzz run (label "fuzz") from its seed corpus.
include(${PROJECT_SOURCE_DIR}/cmake/Fuzzing.cmake)
if(NOT ACRL_CLANGXX)
  message(WARNING "clang++ not found: the fuzz targets are not built (dev.sh installs clang)")
  return()
endif()

set(src ${PROJECT_SOURCE_DIR})
set(seeds ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
# what every reader stands on: numbers, JSON, CSV and text files
file(GLOB io_sources CONFIGURE_DEPENDS ${src}/core/io/*.cc)

acrl_add_fuzz_target(NAME fuzz_parameters
  SOURCES fuzz_parameters.cc ${src}/core/study/parameters.cc ${src}/core/study/live_parameters.cc
          ${src}/core/task/reward.cc ${src}/core/task/trajectory.cc
          ${io_sources}
  CORPUS ${seeds}/parameters)

# the built-in model is compiled in from models/nao_arms.json, as core/robot does
set(nao_data ${CMAKE_CURRENT_BINARY_DIR}/nao_arm_model_data.cc)
add_custom_command(OUTPUT ${nao_data}
  COMMAND ${CMAKE_COMMAND} -DIN=${src}/models/nao_arms.json -DOUT=${nao_data} -DNAME=kNaoArmModelJson
          -P ${src}/core/robot/embed_model.cmake
  DEPENDS ${src}/models/nao_arms.json ${src}/core/robot/embed_model.cmake)
acrl_add_fuzz_target(NAME fuzz_arm_model
  SOURCES fuzz_arm_model.cc ${src}/core/robot/arm_model.cc ${nao_data} ${io_sources}
  CORPUS ${seeds}/arm_model ${src}/models)

set(emg_sources ${src}/core/emg/emg_text_parser.cc ${src}/core/emg/raw_emg_file.cc
    ${src}/core/emg/myo_readings_file.cc ${src}/core/emg/emg_recording_reader.cc ${io_sources})
acrl_add_fuzz_target(NAME fuzz_raw_emg SOURCES fuzz_raw_emg.cc ${emg_sources}
  CORPUS ${seeds}/raw_emg)
acrl_add_fuzz_target(NAME fuzz_myo_readings SOURCES fuzz_myo_readings.cc ${emg_sources}
  CORPUS ${seeds}/myo_readings)

acrl_add_fuzz_target(NAME fuzz_press_csv
  SOURCES fuzz_press_csv.cc ${src}/core/signals/script_files.cc ${io_sources}
  CORPUS ${seeds}/press_csv)
acrl_add_fuzz_target(NAME fuzz_control_script_csv
  SOURCES fuzz_control_script_csv.cc ${src}/core/signals/script_files.cc ${io_sources}
  CORPUS ${seeds}/control_script_csv)

acrl_add_fuzz_target(NAME fuzz_population
  SOURCES fuzz_population.cc ${src}/core/human/population.cc ${src}/core/human/parameter_table.cc
          ${src}/core/human/builtin_populations.cc ${src}/core/random/rng.cc ${io_sources}
  CORPUS ${seeds}/population)

# the armband's notifications (its seeds live beside it in tests/device)
acrl_add_fuzz_target(NAME fuzz_myo_protocol
  SOURCES ${src}/tests/device/fuzz_myo_protocol.cc ${src}/core/device/myo_protocol.cc
          ${src}/core/device/emg_timeline.cc
  CORPUS ${src}/tests/device/fuzz_corpus)
