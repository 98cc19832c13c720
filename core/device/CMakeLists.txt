# The Myo armband. acrl_device_protocol is pure C++ (encoders, parsers, the sample timeline);
# the Bluetooth LE client, which needs QtBluetooth, is a target of its own.
add_library(acrl_device_protocol STATIC myo_protocol.cc emg_timeline.cc)
target_link_libraries(acrl_device_protocol PUBLIC acrl_options)
