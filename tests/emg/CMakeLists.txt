# Tests of the EMG pipeline and recordings ("core"), and of acrl-cli emg / batch --emg ("cli").
acrl_add_test(test_raw_emg_file SOURCES test_raw_emg_file.cc LIBS acrl_emg LABELS core)
