#!/usr/bin/python3
"""A mock BlueZ (org.bluez on the bus in DBUS_SYSTEM_BUS_ADDRESS) with one Thalmic Myo armband.

It serves what QtBluetooth's D-Bus backend uses: the root ObjectManager, an Adapter1, a Device1
that advertises the Myo control service, and, once connected, the armband's GATT services,
characteristics and 0x2902 descriptors as nested child objects. Like the armband it streams EMG
only after a set_mode write with an EMG mode other than 0, and only on characteristics whose
notifications are on; the four EmgData characteristics notify in turn (0, 1, 2, 3, 0, ...) at
100 notifications/s in all, two samples (two lines of the recording) per notification.

Driven by its parent over stdin, one command a line; it exits when stdin closes, so it cannot
outlive the test. It reports on stdout, one JSON object a line:
  {"event": "ready"}                                   the name is owned, the objects exported
  {"event": "write", "uuid": U, "value": HEX, "type": T}   a write to a characteristic
  {"event": "notify", "uuid": U, "on": bool}           StartNotify / StopNotify
  {"event": "connect"} / {"event": "disconnect", "by": "client"|"device"}
  {"event": "stream", "first": L, "end": E}            lines [L, E) of the recording were
                                                       delivered (a run of notifications)
Commands:
  stall          stop sending EMG but stay connected (a stale link)
  stall off      send EMG again after a stall, from where it stopped (a stall shorter than
                 the client's watchdog ends without a reconnect)
  drop           the link is lost: Connected=false, streaming stops
  refuse N       fail the next N Connect calls (org.bluez.Error.Failed)
  hang N         the next N Connect calls never resolve services (never reply)
  adapter off|on|remove|add     power the adapter off or on, or remove / re-add it
  hide-emg on|off                export the GATT tree without the EMG service
  hide-device on|off             the armband stops (or starts again) advertising
  deny on|off                    method calls are refused as a D-Bus policy would (AccessDenied)
  seek L         the next notification carries lines L and L + 1 of the recording (L even)
  load PATH      stream the recording at PATH from its first line from now on
  reset          back to the start: adapter present and on, armband advertising, disconnected,
                 streaming the recording it was started with
  quit
Each command is answered with {"event": "done", "command": ...} once it took effect.
"""

import json
import os
import sys
import time

import dbus
import dbus.mainloop.glib
import dbus.service
from gi.repository import GLib

BLUEZ = "org.bluez"
OM_IFACE = "org.freedesktop.DBus.ObjectManager"
PROPS_IFACE = "org.freedesktop.DBus.Properties"
ADAPTER_IFACE = "org.bluez.Adapter1"
DEVICE_IFACE = "org.bluez.Device1"
SERVICE_IFACE = "org.bluez.GattService1"
CHAR_IFACE = "org.bluez.GattCharacteristic1"
DESC_IFACE = "org.bluez.GattDescriptor1"

ADAPTER_PATH = "/org/bluez/hci0"
ADAPTER_ADDRESS = "00:1A:7D:DA:71:13"
MYO_ADDRESS = "D0:5F:B8:21:54:71"
MYO_PATH = ADAPTER_PATH + "/dev_" + MYO_ADDRESS.replace(":", "_")
MYO_RSSI = -52


def myo_uuid(short_id):
    return "d506%04x-a904-deb9-4748-2c7f4a124842" % short_id


def sig_uuid(short_id):
    return "%08x-0000-1000-8000-00805f9b34fb" % short_id


CONTROL_UUID = myo_uuid(0x0001)
COMMAND_UUID = myo_uuid(0x0401)
EMG_UUIDS = [myo_uuid(s) for s in (0x0105, 0x0205, 0x0305, 0x0405)]
CCCD_UUID = sig_uuid(0x2902)
NOTIFY_RATE_HZ = 100.0


def emit(**event):
    sys.stdout.write(json.dumps(event) + "\n")
    sys.stdout.flush()


def log(text):
    sys.stderr.write("mock_bluez: %s\n" % text)
    sys.stderr.flush()


def byte_array(values):
    return dbus.Array([dbus.Byte(v & 0xFF) for v in values], signature="y")


class BluezObject(dbus.service.Object):
    """An exported object with properties on one interface."""

    def __init__(self, bus, path, iface, props):
        self.path = path
        self.iface = iface
        self.props = props
        self.bus_ref = bus
        dbus.service.Object.__init__(self, bus, path)

    def interfaces(self):
        return {self.iface: self.props}

    def set_props(self, **changes):
        for key, value in changes.items():
            self.props[key] = value
        self.PropertiesChanged(self.iface, changes, [])

    @dbus.service.method(PROPS_IFACE, in_signature="ss", out_signature="v")
    def Get(self, iface, name):
        if iface != self.iface or name not in self.props:
            raise dbus.exceptions.DBusException("No such property " + name,
                                                name="org.freedesktop.DBus.Error.InvalidArgs")
        return self.props[name]

    @dbus.service.method(PROPS_IFACE, in_signature="s", out_signature="a{sv}")
    def GetAll(self, iface):
        return self.props if iface == self.iface else {}

    @dbus.service.method(PROPS_IFACE, in_signature="ssv")
    def Set(self, iface, name, value):
        if iface != self.iface or name not in self.props:
            raise dbus.exceptions.DBusException("No such property " + name,
                                                name="org.freedesktop.DBus.Error.InvalidArgs")
        self.set_props(**{name: value})

    @dbus.service.signal(PROPS_IFACE, signature="sa{sv}as")
    def PropertiesChanged(self, iface, changed, invalidated):
        pass


class Root(dbus.service.Object):
    """The ObjectManager at "/": every other object is listed here."""

    def __init__(self, bus, mock):
        self.mock = mock
        self.objects = {}
        dbus.service.Object.__init__(self, bus, "/")

    def add(self, obj):
        self.objects[obj.path] = obj
        self.InterfacesAdded(dbus.ObjectPath(obj.path), obj.interfaces())

    def remove(self, obj):
        if self.objects.pop(obj.path, None) is None:
            return
        self.InterfacesRemoved(dbus.ObjectPath(obj.path), [obj.iface])
        obj.remove_from_connection()

    @dbus.service.method(OM_IFACE, out_signature="a{oa{sa{sv}}}")
    def GetManagedObjects(self):
        self.mock.check_access()
        return {dbus.ObjectPath(p): o.interfaces() for p, o in self.objects.items()}

    @dbus.service.signal(OM_IFACE, signature="oa{sa{sv}}")
    def InterfacesAdded(self, path, interfaces):
        pass

    @dbus.service.signal(OM_IFACE, signature="oas")
    def InterfacesRemoved(self, path, interfaces):
        pass


class Adapter(BluezObject):
    def __init__(self, bus, mock):
        self.mock = mock
        BluezObject.__init__(self, bus, ADAPTER_PATH, ADAPTER_IFACE, {
            "Address": ADAPTER_ADDRESS, "AddressType": "public", "Name": "mock-hci0",
            "Alias": "mock-hci0", "Class": dbus.UInt32(0), "Powered": dbus.Boolean(True),
            "Discoverable": dbus.Boolean(False), "DiscoverableTimeout": dbus.UInt32(180),
            "Pairable": dbus.Boolean(False), "PairableTimeout": dbus.UInt32(0),
            "Discovering": dbus.Boolean(False), "UUIDs": dbus.Array([], signature="s"),
            "Modalias": "usb:v1D6Bp0246d0542",
        })

    @dbus.service.method(ADAPTER_IFACE)
    def StartDiscovery(self):
        log("StartDiscovery")
        self.mock.check_access()
        if not self.props["Powered"]:
            raise dbus.exceptions.DBusException("Resource Not Ready", name="org.bluez.Error.NotReady")
        self.set_props(Discovering=dbus.Boolean(True))
        # the armband advertises: it appears (or its RSSI refreshes) shortly after the scan starts
        GLib.timeout_add(150, self.mock.advertise)

    @dbus.service.method(ADAPTER_IFACE)
    def StopDiscovery(self):
        log("StopDiscovery")
        self.set_props(Discovering=dbus.Boolean(False))

    @dbus.service.method(ADAPTER_IFACE, in_signature="a{sv}")
    def SetDiscoveryFilter(self, properties):
        log("SetDiscoveryFilter %s" % dict(properties))
        self.mock.check_access()

    @dbus.service.method(ADAPTER_IFACE, out_signature="as")
    def GetDiscoveryFilters(self):
        self.mock.check_access()
        return ["UUIDs", "RSSI", "Pathloss", "Transport", "DuplicateData"]

    @dbus.service.method(ADAPTER_IFACE, in_signature="o")
    def RemoveDevice(self, path):
        log("RemoveDevice %s" % path)
        if path == MYO_PATH:
            self.mock.remove_device()


class Device(BluezObject):
    def __init__(self, bus, mock):
        self.mock = mock
        BluezObject.__init__(self, bus, MYO_PATH, DEVICE_IFACE, {
            "Address": MYO_ADDRESS, "AddressType": "public", "Name": "Myo", "Alias": "Myo",
            "Appearance": dbus.UInt16(0), "Paired": dbus.Boolean(False),
            "Trusted": dbus.Boolean(False), "Blocked": dbus.Boolean(False),
            "LegacyPairing": dbus.Boolean(False), "RSSI": dbus.Int16(MYO_RSSI),
            "Connected": dbus.Boolean(False), "ServicesResolved": dbus.Boolean(False),
            "UUIDs": dbus.Array([CONTROL_UUID], signature="s"),
            "Adapter": dbus.ObjectPath(ADAPTER_PATH),
        })

    @dbus.service.method(DEVICE_IFACE, async_callbacks=("ok", "fail"))
    def Connect(self, ok, fail):
        self.mock.connect(ok, fail)

    @dbus.service.method(DEVICE_IFACE)
    def Disconnect(self):
        log("Disconnect")
        self.mock.disconnect("client")

    @dbus.service.method(DEVICE_IFACE, in_signature="s")
    def ConnectProfile(self, uuid):
        raise dbus.exceptions.DBusException("Not supported", name="org.bluez.Error.NotSupported")

    @dbus.service.method(DEVICE_IFACE)
    def Pair(self):
        raise dbus.exceptions.DBusException("Not supported", name="org.bluez.Error.NotSupported")


class Service(BluezObject):
    def __init__(self, bus, path, uuid):
        BluezObject.__init__(self, bus, path, SERVICE_IFACE, {
            "UUID": uuid, "Primary": dbus.Boolean(True), "Device": dbus.ObjectPath(MYO_PATH),
            "Includes": dbus.Array([], signature="o"),
        })


class Characteristic(BluezObject):
    def __init__(self, bus, mock, path, service, uuid, flags, value):
        self.mock = mock
        BluezObject.__init__(self, bus, path, CHAR_IFACE, {
            "UUID": uuid, "Service": dbus.ObjectPath(service.path), "Value": byte_array(value),
            "Notifying": dbus.Boolean(False), "Flags": dbus.Array(flags, signature="s"),
        })

    @dbus.service.method(CHAR_IFACE, in_signature="a{sv}", out_signature="ay")
    def ReadValue(self, options):
        return self.props["Value"]

    @dbus.service.method(CHAR_IFACE, in_signature="aya{sv}")
    def WriteValue(self, value, options):
        data = bytes(value)
        kind = str(options.get("type", "request"))
        emit(event="write", uuid=str(self.props["UUID"]), value=data.hex(), type=kind)
        self.props["Value"] = byte_array(data)
        if str(self.props["UUID"]) == COMMAND_UUID:
            self.mock.command(data)

    @dbus.service.method(CHAR_IFACE)
    def StartNotify(self):
        self.props["Notifying"] = dbus.Boolean(True)
        self.PropertiesChanged(CHAR_IFACE, {"Notifying": dbus.Boolean(True)}, [])
        emit(event="notify", uuid=str(self.props["UUID"]), on=True)

    @dbus.service.method(CHAR_IFACE)
    def StopNotify(self):
        self.props["Notifying"] = dbus.Boolean(False)
        self.PropertiesChanged(CHAR_IFACE, {"Notifying": dbus.Boolean(False)}, [])
        emit(event="notify", uuid=str(self.props["UUID"]), on=False)

    def notify(self, data):
        self.props["Value"] = byte_array(data)
        self.PropertiesChanged(CHAR_IFACE, {"Value": self.props["Value"]}, [])


class Descriptor(BluezObject):
    def __init__(self, bus, path, characteristic):
        BluezObject.__init__(self, bus, path, DESC_IFACE, {
            "UUID": CCCD_UUID, "Characteristic": dbus.ObjectPath(characteristic.path),
            "Value": byte_array([0, 0]), "Flags": dbus.Array(["read", "write"], signature="s"),
        })

    @dbus.service.method(DESC_IFACE, in_signature="a{sv}", out_signature="ay")
    def ReadValue(self, options):
        return self.props["Value"]

    @dbus.service.method(DESC_IFACE, in_signature="aya{sv}")
    def WriteValue(self, value, options):
        self.props["Value"] = byte_array(bytes(value))


class Myo:
    """The armband's state, the GATT tree while connected, and the EMG stream."""

    def __init__(self, bus, data_path):
        self.bus = bus
        self.lines = []
        self.root = Root(bus, self)
        self.adapter = None
        self.device = None
        self.gatt = []
        self.emg_chars = []
        self.refuse = 0
        self.hang = 0
        self.hide_emg = False
        self.hide_device = False
        self.deny = False
        self.emg_mode = 0
        self.stalled = False
        self.cursor = 0  # next line of the recording to send
        self.streaming = False
        self.segment_first = None  # first line of the run of delivered notifications
        self.stream_start_s = 0.0
        self.sent = 0
        self.first_path = self.path = data_path
        self.load(data_path)
        self.add_adapter()
        GLib.timeout_add(4, self.tick)

    def load(self, data_path):
        lines = []
        with open(data_path) as f:
            for row in f:
                if row.strip():
                    lines.append([int(v) for v in row.strip().split(",")[:8]])
        self.end_segment()
        self.path = data_path
        self.lines = lines
        self.cursor = 0

    def seek(self, line):
        self.end_segment()
        self.cursor = max(0, min(line - line % 2, len(self.lines) - 2))

    # ---- adapter and device -------------------------------------------------------------------
    def add_adapter(self):
        if self.adapter is None:
            self.adapter = Adapter(self.bus, self)
            self.root.add(self.adapter)

    def remove_adapter(self):
        self.remove_device()
        if self.adapter is not None:
            self.root.remove(self.adapter)
            self.adapter = None

    def check_access(self):
        if self.deny:
            raise dbus.exceptions.DBusException(
                "Rejected send message: not allowed by the bus policy",
                name="org.freedesktop.DBus.Error.AccessDenied")

    def reset(self):
        if self.path != self.first_path:
            self.load(self.first_path)
        self.refuse = self.hang = 0
        self.hide_emg = self.hide_device = self.deny = False
        self.disconnect("device")
        self.add_adapter()
        if not self.adapter.props["Powered"]:
            self.adapter.set_props(Powered=dbus.Boolean(True))
        if self.adapter.props["Discovering"]:
            self.adapter.set_props(Discovering=dbus.Boolean(False))

    def advertise(self):
        if self.hide_device:
            return False
        if self.adapter is None or not self.adapter.props["Discovering"]:
            return False
        if self.device is None:
            log("advertising")
            self.device = Device(self.bus, self)
            self.root.add(self.device)
        else:
            self.device.set_props(RSSI=dbus.Int16(MYO_RSSI))
        return False

    def remove_device(self):
        if self.device is None:
            return
        self.disconnect("device")
        self.root.remove(self.device)
        self.device = None

    # ---- connection ---------------------------------------------------------------------------
    def connect(self, ok, fail):
        emit(event="connect")
        if self.refuse > 0:
            self.refuse -= 1
            fail(dbus.exceptions.DBusException("le-connection-abort-by-local",
                                               name="org.bluez.Error.Failed"))
            return
        if self.hang > 0:
            self.hang -= 1
            self.device.set_props(Connected=dbus.Boolean(True))
            return  # never resolves services and never replies, as BlueZ can
        if not self.gatt:
            self.export_gatt()
        self.device.set_props(Connected=dbus.Boolean(True))
        self.device.set_props(ServicesResolved=dbus.Boolean(True))
        ok()

    def disconnect(self, by):
        self.stop_stream()
        self.emg_mode = 0
        self.stalled = False
        for obj in reversed(self.gatt):
            self.root.remove(obj)
        self.gatt = []
        self.emg_chars = []
        if self.device is not None and (self.device.props["Connected"] or
                                        self.device.props["ServicesResolved"]):
            self.device.set_props(ServicesResolved=dbus.Boolean(False))
            self.device.set_props(Connected=dbus.Boolean(False))
            emit(event="disconnect", by=by)

    def export_gatt(self):
        handle = [0x000F]

        def path_under(parent, kind):
            handle[0] += 1
            return "%s/%s%04x" % (parent, kind, handle[0])

        def add(obj):
            self.gatt.append(obj)
            self.root.add(obj)
            return obj

        def service(uuid):
            return add(Service(self.bus, path_under(MYO_PATH, "service"), uuid))

        def characteristic(svc, uuid, flags, value=(), cccd=False):
            c = add(Characteristic(self.bus, self, path_under(svc.path, "char"), svc, uuid,
                                   flags, value))
            if cccd:
                add(Descriptor(self.bus, path_under(c.path, "desc"), c))
            return c

        control = service(CONTROL_UUID)
        info = [0x21, 0x54, 0x71, 0xb8, 0x5f, 0xd0, 0x06, 0x00, 0x00, 0x00, 0x00, 0x00, 0x01]
        characteristic(control, myo_uuid(0x0101), ["read"], info + [0] * 7)
        characteristic(control, myo_uuid(0x0201), ["read"], [1, 0, 5, 0, 0xb2, 0x07, 2, 0])
        characteristic(control, COMMAND_UUID, ["write", "write-without-response"])
        if not self.hide_emg:
            emg = service(myo_uuid(0x0005))
            self.emg_chars = [characteristic(emg, u, ["notify"], [0] * 16, cccd=True)
                              for u in EMG_UUIDS]
        battery = service(sig_uuid(0x180F))
        characteristic(battery, sig_uuid(0x2A19), ["read", "notify"], [87], cccd=True)

    # ---- the armband's commands and the EMG stream --------------------------------------------
    def command(self, data):
        if len(data) == 5 and data[0] == 0x01 and data[1] == 0x03:
            self.emg_mode = data[2]
            if self.emg_mode == 0:
                self.stop_stream()

    def end_segment(self):
        if self.segment_first is not None:
            emit(event="stream", first=self.segment_first, end=self.cursor)
            self.segment_first = None

    def stop_stream(self):
        self.end_segment()
        self.streaming = False

    def tick(self):
        streaming = (self.emg_mode != 0 and not self.stalled and len(self.emg_chars) == 4 and
                     any(c.props["Notifying"] for c in self.emg_chars))
        if not streaming:
            self.stop_stream()
            return True
        now = time.monotonic()
        if not self.streaming:
            self.streaming = True
            self.stream_start_s = now
            self.sent = 0
        # catch up on every notification that is due, so that the rate holds under load
        due = int((now - self.stream_start_s) * NOTIFY_RATE_HZ) + 1
        while self.sent < due:
            if self.cursor + 2 > len(self.lines):
                self.stop_stream()
                self.cursor = 0
                return True
            char = self.emg_chars[(self.cursor // 2) % 4]
            if char.props["Notifying"]:
                if self.segment_first is None:
                    self.segment_first = self.cursor
                char.notify(self.lines[self.cursor] + self.lines[self.cursor + 1])
            else:
                self.end_segment()  # the armband sends it, nobody receives it
            self.cursor += 2
            self.sent += 1
        return True


def handle_command(mock, line, loop):
    words = line.split()
    if not words:
        return
    name, arg = words[0], (words[1] if len(words) > 1 else "")
    if name == "stall":
        mock.stalled = arg != "off"
    elif name == "drop":
        mock.disconnect("device")
    elif name == "refuse":
        mock.refuse = int(arg)
    elif name == "hang":
        mock.hang = int(arg)
    elif name == "adapter" and arg in ("off", "on"):
        if mock.adapter is not None:
            mock.adapter.set_props(Powered=dbus.Boolean(arg == "on"))
    elif name == "adapter" and arg == "remove":
        mock.remove_adapter()
    elif name == "adapter" and arg == "add":
        mock.add_adapter()
    elif name == "hide-emg":
        mock.hide_emg = arg == "on"
    elif name == "hide-device":
        mock.hide_device = arg == "on"
        if mock.hide_device:
            mock.remove_device()
    elif name == "deny":
        mock.deny = arg == "on"
    elif name == "seek":
        mock.seek(int(arg))
    elif name == "load":
        mock.load(line.split(None, 1)[1])
    elif name == "reset":
        mock.reset()
    elif name == "quit":
        loop.quit()
    else:
        log("unknown command: " + line)
        return
    emit(event="done", command=line)


def main():
    data_path = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "..", "data", "myo-readings", "21547-1", "1.txt")
    dbus.mainloop.glib.DBusGMainLoop(set_as_default=True)
    bus = dbus.bus.BusConnection(os.environ["DBUS_SYSTEM_BUS_ADDRESS"])
    mock = Myo(bus, data_path)
    name = dbus.service.BusName(BLUEZ, bus, do_not_queue=True)
    loop = GLib.MainLoop()

    buffer = [b""]

    def on_stdin(fd, condition):
        chunk = os.read(fd, 4096)
        if not chunk:  # the parent is gone or closed our stdin: leave
            loop.quit()
            return False
        buffer[0] += chunk
        while b"\n" in buffer[0]:
            line, buffer[0] = buffer[0].split(b"\n", 1)
            handle_command(mock, line.decode().strip(), loop)
        return True

    GLib.io_add_watch(sys.stdin.fileno(), GLib.IO_IN | GLib.IO_HUP, on_stdin)
    emit(event="ready", address=MYO_ADDRESS, lines=len(mock.lines))
    loop.run()
    del name


if __name__ == "__main__":
    main()
