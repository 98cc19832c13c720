# tests of the Myo protocol, the BLE client and the mock BlueZ
