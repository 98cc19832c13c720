# The Debian package end to end (label "package"): cpack, lintian, apt-get install, the
# installed programs run from an empty folder without the build tree, apt-get remove. It installs
# into /usr, so it runs alone; it needs root (skipped without) and, with CI set, fails rather
# than skips when lintian, appstreamcli or desktop-file-validate is missing.
add_test(NAME test_package
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_package.sh ${CMAKE_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(test_package PROPERTIES LABELS package RUN_SERIAL TRUE TIMEOUT 900
                     SKIP_RETURN_CODE 77)
