# The documentation stays true (label "docs"): docs/cli.md is the reference acrl-cli writes from
# the definitions --help shows, the man pages format cleanly, and the bash completion completes.
if(ACRL_CORE_ONLY)
  return()
endif()
add_test(NAME docs_cli_reference_current
         COMMAND ${CMAKE_COMMAND} -DACRL_CLI=$<TARGET_FILE:acrl-cli>
                 -DCOMMITTED=${PROJECT_SOURCE_DIR}/docs/cli.md
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cli_reference.cmake)
add_test(NAME docs_bash_completion
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_bash_completion.sh $<TARGET_FILE:acrl-cli>
                 ${CMAKE_CURRENT_BINARY_DIR}/completion)
set_tests_properties(docs_cli_reference_current docs_bash_completion PROPERTIES LABELS docs)
find_program(ACRL_GROFF groff)
find_program(ACRL_MAN man)
if(ACRL_GROFF AND ACRL_MAN)
  add_test(NAME docs_man_pages
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_man_pages.sh $<TARGET_FILE:acrl-cli>
                   ${CMAKE_CURRENT_BINARY_DIR}/man)
  set_tests_properties(docs_man_pages PROPERTIES LABELS docs)
endif()
