# The Myo armband. acrl_device_protocol is pure C++ (encoders, parsers, the sample timeline);
# the Bluetooth LE client, which needs QtBluetooth, is a target of its own.
add_library(acrl_device_protocol STATIC myo_protocol.cc emg_timeline.cc)
target_link_libraries(acrl_device_protocol PUBLIC acrl_options)

# The Bluetooth LE client of the armband: scanner, client and its error codes (QtBluetooth; on
# Linux the BlueZ D-Bus backend). QtDBus, which QtBluetooth uses on Linux anyway, lets the
# scanner ask BlueZ why it cannot scan.
if(ACRL_CORE_ONLY)
  return()
endif()
find_package(Qt6 REQUIRED COMPONENTS DBus)
add_library(acrl_device_myo STATIC myo_error.cc myo_scanner.cc myo_client.cc bluez_probe.cc)
set_target_properties(acrl_device_myo PROPERTIES AUTOMOC ON)
target_link_libraries(acrl_device_myo PUBLIC acrl_options acrl_device_protocol Qt6::Core Qt6::Bluetooth
                      PRIVATE Qt6::DBus)
