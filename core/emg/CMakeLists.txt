# EMG pipeline and recordings: plain C++ (no Qt). Stages, calibration, the streaming and
# offline pipeline, the recording file formats and the replayed control source.
add_library(acrl_emg STATIC emg_text_parser.cc raw_emg_file.cc)
target_link_libraries(acrl_emg PUBLIC acrl_options acrl_io acrl_signals acrl_stats
                      acrl_device_protocol)
