# libFuzzer targets (tests/fuzz/README.md). They are built with clang (Debian's clang and
# libclang-rt-14-dev), whatever compiler builds the rest, straight from the sources they need:
# each source is compiled once, with coverage instrumentation, ASan and UBSan, and shared by
# every target that lists it; header dependencies come from clang's depfiles.
#
#   acrl_add_fuzz_target(NAME name SOURCES harness.cc core/... CORPUS seed-dir... [SECONDS n])
#
# builds tests/NAME in the build folder (part of `all`) and adds the ctest entry NAME (label "fuzz"): a
# fuzz run of SECONDS (default 10) that starts from the seed folders, with the new inputs it
# finds kept in the build folder (corpus/NAME) for the next run. The run fails on a crash, a
# sanitizer report, a leak, an input that takes over 5 s, or over 1 GB of memory.
find_program(ACRL_CLANGXX NAMES clang++-14 clang++)

set(ACRL_FUZZ_OBJECT_FLAGS -std=c++17 -O1 -g -Wall -Wextra -Werror -I${PROJECT_SOURCE_DIR}
    -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined)
get_target_property(_acrl_fuzz_eigen Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
foreach(_dir IN LISTS _acrl_fuzz_eigen)
  list(APPEND ACRL_FUZZ_OBJECT_FLAGS -isystem ${_dir})
endforeach()

# One object per source, compiled once for every fuzz target of this directory.
function(_acrl_fuzz_object out source)
  cmake_path(ABSOLUTE_PATH source BASE_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} NORMALIZE)
  cmake_path(IS_PREFIX PROJECT_BINARY_DIR ${source} NORMALIZE _generated)
  if(_generated)
    file(RELATIVE_PATH _rel ${PROJECT_BINARY_DIR} ${source})
  else()
    file(RELATIVE_PATH _rel ${PROJECT_SOURCE_DIR} ${source})
  endif()
  string(MAKE_C_IDENTIFIER "${_rel}" _id)
  set(_obj ${CMAKE_CURRENT_BINARY_DIR}/objects/${_id}.o)
  get_property(_known DIRECTORY PROPERTY ACRL_FUZZ_OBJECTS)
  if(NOT _obj IN_LIST _known)
    add_custom_command(
      OUTPUT ${_obj}
      COMMAND ${CMAKE_CXX_COMPILER_LAUNCHER} ${ACRL_CLANGXX} ${ACRL_FUZZ_OBJECT_FLAGS}
              -MD -MT ${_obj} -MF ${_obj}.d -c ${source} -o ${_obj}
      DEPENDS ${source}
      DEPFILE ${_obj}.d
      COMMENT "Compiling ${_rel} for the fuzz targets (clang)"
      VERBATIM)
    set_property(DIRECTORY APPEND PROPERTY ACRL_FUZZ_OBJECTS ${_obj})
  endif()
  set(${out} ${_obj} PARENT_SCOPE)
endfunction()

function(acrl_add_fuzz_target)
  cmake_parse_arguments(F "" "NAME;SECONDS" "SOURCES;CORPUS" ${ARGN})
  if(NOT F_SECONDS)
    set(F_SECONDS 10)
  endif()
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/objects ${CMAKE_CURRENT_BINARY_DIR}/corpus/${F_NAME})
  set(_objects)
  foreach(_source IN LISTS F_SOURCES)
    _acrl_fuzz_object(_obj ${_source})
    list(APPEND _objects ${_obj})
  endforeach()
  set(_bin ${CMAKE_BINARY_DIR}/tests/${F_NAME})  # beside the other test programs
  add_custom_command(
    OUTPUT ${_bin}
    COMMAND ${ACRL_CLANGXX} -fsanitize=fuzzer,address,undefined ${_objects} -o ${_bin}
    DEPENDS ${_objects}
    COMMENT "Linking the fuzz target ${F_NAME} (clang)"
    VERBATIM)
  add_custom_target(${F_NAME} ALL DEPENDS ${_bin})
  add_test(NAME ${F_NAME}
           COMMAND ${_bin} -max_total_time=${F_SECONDS} -seed=1 -timeout=5 -rss_limit_mb=1024
                   -max_len=16384 -print_final_stats=1 ${CMAKE_CURRENT_BINARY_DIR}/corpus/${F_NAME}
                   ${F_CORPUS})
  set_tests_properties(${F_NAME} PROPERTIES LABELS fuzz TIMEOUT 120)
endfunction()
