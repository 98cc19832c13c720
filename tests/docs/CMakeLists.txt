# The documentation stays true (label docs): every shell block of README.md runs, small, in an
# empty folder (readme_commands.py says how it is made small and which blocks are not run, and
# why).
if(NOT ACRL_CORE_ONLY AND NOT ACRL_SANITIZE AND NOT ACRL_SANITIZE_THREAD)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME docs_readme_commands
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/readme_commands.py
                   ${PROJECT_SOURCE_DIR}/README.md ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(docs_readme_commands PROPERTIES LABELS docs TIMEOUT 900)
endif()
