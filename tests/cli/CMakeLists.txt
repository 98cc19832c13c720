acrl_add_test(test_cli_batch SOURCES test_cli_batch.cc LIBS acrl_io LABELS cli)
add_dependencies(test_cli_batch acrl-cli)
