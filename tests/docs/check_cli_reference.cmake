# Fails when the committed docs/cli.md is not what `acrl-cli reference --format markdown` writes
# now: an option, a command or a help text changed without the reference being regenerated.
# Run by ctest: cmake -DACRL_CLI=... -DCOMMITTED=.../docs/cli.md -DWORK=... -P this file
execute_process(COMMAND ${ACRL_CLI} reference --format markdown --out ${WORK}/cli.md
                RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "acrl-cli reference --format markdown failed (exit ${status})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${COMMITTED} ${WORK}/cli.md
                RESULT_VARIABLE differs)
if(NOT differs EQUAL 0)
  message(FATAL_ERROR
          "docs/cli.md is not the reference that acrl-cli writes now. Regenerate it with\n"
          "  cmake --build build --target cli_reference && cp build/docs/cli.md docs/cli.md\n"
          "and commit it (see the differences with: diff docs/cli.md build/docs/cli.md).")
endif()
