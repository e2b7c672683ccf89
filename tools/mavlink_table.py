#!/usr/bin/env python3
"""Writes core/device/MavlinkTable.inc: every MAVLink message MagBench can check.

The table holds, for each message of ardupilotmega.xml and every file it includes (common.xml,
standard.xml, minimal.xml, uAvionix.xml, icarous.xml, loweheiser.xml, cubepilot.xml,
csAirLink.xml), its id, CRC_EXTRA, payload length with and without the extension fields, and its
name. It is computed here from the message definitions alone (MAVLink's published rules), with
no code of any MAVLink library:

* Wire order: the fields before <extensions/> sorted by the size of their element type, largest
  first, stable for equal sizes; then the extension fields in the order the XML declares them.
* Length: the sum over fields of element size x array length.
* CRC_EXTRA: CRC-16/MCRF4XX ("X.25") over "NAME " and then, for each non-extension field in wire
  order, "type " (without any array size; uint8_t_mavlink_version counts as uint8_t), "name ",
  and the array length as one byte if the field is an array; extra = (crc & 0xFF) ^ (crc >> 8).

Source: github.com/mavlink/mavlink, message_definitions/v1.0, at commit SOURCE_COMMIT below.

    python3 tools/mavlink_table.py --git-dir /path/to/mavlink.git [--commit REV] \
        [-o core/device/MavlinkTable.inc]
    python3 tools/mavlink_table.py --dir /path/to/message_definitions/v1.0 [-o ...]

Python 3, standard library only. It checks the known CRC_EXTRA values of the messages MagBench
uses before writing anything.
"""

import argparse
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

SOURCE_COMMIT = "de1e078a3a7c53c9262a95b7417959a0f8bf4150"  # mavlink/mavlink, 2026-07-22
ROOT_FILE = "ardupilotmega.xml"
DEFINITIONS = "message_definitions/v1.0"

TYPE_SIZES = {
    "char": 1, "int8_t": 1, "uint8_t": 1, "uint8_t_mavlink_version": 1,
    "int16_t": 2, "uint16_t": 2,
    "int32_t": 4, "uint32_t": 4, "float": 4,
    "int64_t": 8, "uint64_t": 8, "double": 8,
}

# Published CRC_EXTRA values (the MAVLink documentation's message pages): the self-check.
KNOWN_EXTRA = {
    "HEARTBEAT": 50, "PARAM_VALUE": 220, "PARAM_SET": 168, "SCALED_IMU": 170, "RAW_IMU": 144,
    "HIGHRES_IMU": 93, "SCALED_IMU2": 76, "SCALED_IMU3": 46, "STATUSTEXT": 83,
    "COMMAND_LONG": 152, "COMMAND_ACK": 143, "PARAM_REQUEST_READ": 214,
    "PARAM_REQUEST_LIST": 159, "REQUEST_DATA_STREAM": 148, "ATTITUDE": 39, "GPS_RAW_INT": 24,
}


def crc_x25(data, crc=0xFFFF):
    """CRC-16/MCRF4XX, byte-wise as the MAVLink spec writes it."""
    for b in data:
        tmp = b ^ (crc & 0xFF)
        tmp = (tmp ^ (tmp << 4)) & 0xFF
        crc = ((crc >> 8) ^ (tmp << 8) ^ (tmp << 3) ^ (tmp >> 4)) & 0xFFFF
    return crc


class Field:
    def __init__(self, element, extension):
        self.name = element.get("name")
        spec = element.get("type")
        self.array = 0
        if "[" in spec:
            base, rest = spec.split("[", 1)
            self.array = int(rest.rstrip("]"))
            spec = base
        if spec not in TYPE_SIZES:
            raise SystemExit(f"field {self.name}: unknown type {spec}")
        self.type = spec
        self.extension = extension

    @property
    def element_size(self):
        return TYPE_SIZES[self.type]

    @property
    def size(self):
        return self.element_size * max(1, self.array)

    @property
    def crc_type(self):
        return "uint8_t" if self.type == "uint8_t_mavlink_version" else self.type


class Message:
    def __init__(self, element, source):
        self.id = int(element.get("id"))
        self.name = element.get("name")
        self.source = source
        self.fields = []
        extension = False
        for child in element:
            if child.tag == "extensions":
                extension = True
            elif child.tag == "field":
                self.fields.append(Field(child, extension))
        base = [f for f in self.fields if not f.extension]
        # sorted() is stable: equal sizes keep their declaration order.
        self.wire = sorted(base, key=lambda f: -f.element_size) + [
            f for f in self.fields if f.extension]
        self.base_length = sum(f.size for f in base)
        self.length = sum(f.size for f in self.fields)
        crc = crc_x25((self.name + " ").encode())
        for f in self.wire:
            if f.extension:
                continue
            crc = crc_x25((f.crc_type + " ").encode(), crc)
            crc = crc_x25((f.name + " ").encode(), crc)
            if f.array:
                crc = crc_x25(bytes([f.array]), crc)
        self.crc_extra = (crc & 0xFF) ^ (crc >> 8)

    def key(self):
        return (self.name, self.crc_extra, self.length, self.base_length)


def reader(args):
    if args.dir:
        def read(name):
            with open(os.path.join(args.dir, name), "rb") as f:
                return f.read()
        return read, None
    commit = subprocess.run(["git", "--git-dir", args.git_dir, "rev-parse", args.commit],
                            check=True, capture_output=True, text=True).stdout.strip()

    def read(name):
        return subprocess.run(["git", "--git-dir", args.git_dir, "show",
                               f"{commit}:{DEFINITIONS}/{name}"],
                              check=True, capture_output=True).stdout
    return read, commit


def collect(read, name, seen, messages):
    """The messages of `name` and of what it includes, each file once."""
    if name in seen:
        return
    seen.append(name)
    root = ET.fromstring(read(name))
    for inc in root.findall("include"):
        collect(read, inc.text.strip(), seen, messages)
    for element in root.iter("message"):
        m = Message(element, name)
        old = messages.get(m.id)
        if old and old.key() != m.key():
            raise SystemExit(f"message id {m.id}: {old.name} in {old.source} and {m.name} in "
                             f"{m.source} differ")
        messages.setdefault(m.id, m)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    where = parser.add_mutually_exclusive_group(required=True)
    where.add_argument("--git-dir", help="a (bare) clone of mavlink/mavlink")
    where.add_argument("--dir", help="a message_definitions/v1.0 folder")
    parser.add_argument("--commit", default="HEAD")
    parser.add_argument("-o", "--output", default=os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "..", "core", "device", "MavlinkTable.inc"))
    args = parser.parse_args()

    read, commit = reader(args)
    if commit and commit != SOURCE_COMMIT:
        print(f"note: reading {commit}, the table was last made from {SOURCE_COMMIT}",
              file=sys.stderr)
    files, messages = [], {}
    collect(read, ROOT_FILE, files, messages)

    by_name = {m.name: m for m in messages.values()}
    wrong = [f"{n}: {by_name[n].crc_extra if n in by_name else 'missing'} (expected {v})"
             for n, v in KNOWN_EXTRA.items() if n not in by_name or by_name[n].crc_extra != v]
    if wrong:
        raise SystemExit("CRC_EXTRA self-check failed: " + "; ".join(wrong))
    if any(m.length > 255 for m in messages.values()):
        raise SystemExit("a payload longer than 255 bytes")

    lines = [
        "// Generated by tools/mavlink_table.py: do not edit. Every message of ardupilotmega.xml",
        "// and the files it includes (" + ", ".join(files) + "),",
        f"// mavlink/mavlink {DEFINITIONS} at {commit or 'a local folder'}.",
        "// {id, CRC_EXTRA, length with extensions, length without, name}, sorted by id.",
    ]
    for m in sorted(messages.values(), key=lambda m: m.id):
        lines.append(f'{{{m.id}u, {m.crc_extra}, {m.length}, {m.base_length}, "{m.name}"}}, '
                     f"// {m.source}")
    with open(args.output, "w", encoding="ascii", newline="\n") as out:
        out.write("\n".join(lines) + "\n")
    print(f"{len(messages)} messages from {len(files)} files -> {args.output}")


if __name__ == "__main__":
    main()
