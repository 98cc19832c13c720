# The documentation stays true (label "docs"): every shell block of README.md runs, small, in an
# empty folder (readme_commands.py says how it is made small and which blocks are not run, and
# why); docs/cli.md is the reference acrl-cli writes from the definitions --help shows, the man
# pages format cleanly, and the bash completion completes.
if(ACRL_CORE_ONLY)
  return()
endif()
if(NOT ACRL_SANITIZE AND NOT ACRL_SANITIZE_THREAD)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME docs_readme_commands
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/readme_commands.py
                   ${PROJECT_SOURCE_DIR}/README.md ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(docs_readme_commands PROPERTIES LABELS docs TIMEOUT 900)
endif()
add_test(NAME docs_cli_reference_current
         COMMAND ${CMAKE_COMMAND} -DACRL_CLI=$<TARGET_FILE:acrl-cli>
                 -DCOMMITTED=${PROJECT_SOURCE_DIR}/docs/cli.md
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cli_reference.cmake)
add_test(NAME docs_bash_completion
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_bash_completion.sh $<TARGET_FILE:acrl-cli>
                 ${CMAKE_CURRENT_BINARY_DIR}/completion)
set_tests_properties(docs_cli_reference_current docs_bash_completion PROPERTIES LABELS docs)
# groff and man (dev.sh installs them); with CI set their absence fails the configure
find_program(ACRL_GROFF groff)
find_program(ACRL_MAN man)
if(NOT (ACRL_GROFF AND ACRL_MAN) AND DEFINED ENV{CI})
  message(FATAL_ERROR "CI is set but groff or man is missing: ./dev.sh installs groff-base, man-db")
endif()
if(ACRL_GROFF AND ACRL_MAN)
  add_test(NAME docs_man_pages
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_man_pages.sh $<TARGET_FILE:acrl-cli>
                   ${CMAKE_CURRENT_BINARY_DIR}/man)
  set_tests_properties(docs_man_pages PROPERTIES LABELS docs)
endif()
