acrl_add_test(test_csv SOURCES test_csv.cc LIBS acrl_io LABELS core)
acrl_add_test(test_json SOURCES test_json.cc LIBS acrl_io LABELS core)
acrl_add_test(test_number_format SOURCES test_number_format.cc LIBS acrl_io LABELS core)
acrl_add_test(test_text_file SOURCES test_text_file.cc LIBS acrl_io LABELS core)
