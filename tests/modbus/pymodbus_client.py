#!/usr/bin/env python3
"""The independent Modbus client of Swath's Modbus tests: pymodbus 3.x, no Swath code.

It decodes the registers with pymodbus's own conversions (convert_from_registers, big-endian
word order) and computes what the map should hold straight from the measurement file
(docs/modbus.md): the border resampled by arc length along the closed polygon, its own code.
Every action prints one line of JSON on stdout and exits 0 unless the exchange itself failed.

  read       --port P                  every register, decoded (mm), the robot's read sequence
  expect     --file M.json --rim-points N [--part K]   what the map should say, from the file
  ack        --port P --job J [--single]   acknowledge job J (function 16, or 6 on the low word)
  wait-job   --port P --job J [--timeout S] until ready = 1 and job = J
  exceptions --port P                  every bad request, its exception code
"""

import argparse
import bisect
import json
import math
import socket
import struct
import sys
import time

from pymodbus.client import ModbusTcpClient

DT = ModbusTcpClient.DATATYPE
RIM = 100  # first rim register (docs/modbus.md)
HEADER = 18  # registers 0 .. 17 carry values


def connect(port):
    client = ModbusTcpClient("127.0.0.1", port=port, timeout=3, retries=0)
    if not client.connect():
        sys.exit(f"cannot connect to 127.0.0.1:{port}")
    return client


def read_block(client, address, count):
    """`count` holding registers from `address`, in reads of at most 125."""
    out = []
    while count > 0:
        n = min(count, 125)
        rr = client.read_holding_registers(address, count=n)
        if rr.isError():
            sys.exit(f"read {address}+{n} failed: {rr}")
        out.extend(rr.registers)
        address, count = address + n, count - n
    return out


def u32(words):
    return client_convert(words, DT.UINT32)


def i32_mm(words):
    return client_convert(words, DT.INT32) / 1000.0


def client_convert(words, data_type):
    return ModbusTcpClient.convert_from_registers(list(words), data_type=data_type, word_order="big")


def decode_header(w):
    return {
        "version": w[0],
        "ready": w[1],
        "job": u32(w[2:4]),
        "sequence": u32(w[4:6]),
        "pending": w[6],
        "rim_count": w[7],
        "ack": u32(w[8:10]),
        "center": [i32_mm(w[10:12]), i32_mm(w[12:14])],
        "rim_height_mm": i32_mm(w[14:16]),
        "top_height_mm": i32_mm(w[16:18]),
    }


def action_read(args):
    client = connect(args.port)
    before = decode_header(read_block(client, 0, HEADER))
    n = before["rim_count"]
    words = read_block(client, 0, RIM + 4 * n)
    after = decode_header(read_block(client, 0, HEADER))
    client.close()
    out = decode_header(words)
    out["rim"] = [[i32_mm(words[RIM + 4 * k : RIM + 4 * k + 2]), i32_mm(words[RIM + 4 * k + 2 : RIM + 4 * k + 4])] for k in range(n)]
    out["reserved_nonzero"] = sum(1 for v in words[HEADER:RIM] if v != 0)
    out["registers"] = len(words)
    out["consistent"] = before["job"] == after["job"] == out["job"]
    print(json.dumps(out))


def resample(border, count):
    """`count` points k·L/count along the closed polygon (last point back to the first)."""
    closed = border + [border[0]]
    cum = [0.0]
    for a, b in zip(closed, closed[1:]):
        cum.append(cum[-1] + math.dist(a, b))
    total = cum[-1]
    out = []
    for k in range(count):
        s = total * k / count
        i = min(max(bisect.bisect_right(cum, s) - 1, 0), len(border) - 1)
        seg = cum[i + 1] - cum[i]
        t = (s - cum[i]) / seg if seg > 0 else 0.0
        a, b = closed[i], closed[i + 1]
        out.append([a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])])
    return out


def action_expect(args):
    with open(args.file, encoding="utf-8") as f:
        doc = json.load(f)
    if "parts" in doc:
        parts = doc["parts"]
        part = parts[args.part - 1] if args.part else next(p for p in parts if p.get("role") != "board")
    else:
        part = doc
    print(json.dumps({
        "center": part["center"],
        "rim_height_mm": part["border_height_mm"],
        "top_height_mm": part["top_height_mm"],
        "rim": resample([list(map(float, p)) for p in part["border"]], args.rim_points),
    }))


def action_ack(args):
    client = connect(args.port)
    if args.single:
        rr = client.write_register(9, args.job & 0xFFFF)
    else:
        rr = client.write_registers(8, ModbusTcpClient.convert_to_registers(args.job, DT.UINT32, word_order="big"))
    after = decode_header(read_block(client, 0, HEADER))
    client.close()
    print(json.dumps({"error": rr.isError(), "after": after}))


def action_wait_job(args):
    client = connect(args.port)
    deadline = time.monotonic() + args.timeout
    while True:
        header = decode_header(read_block(client, 0, HEADER))
        if header["ready"] == 1 and header["job"] == args.job:
            break
        if time.monotonic() > deadline:
            client.close()
            sys.exit(f"job {args.job} not ready within {args.timeout} s; last header {json.dumps(header)}")
        time.sleep(0.05)
    client.close()
    print(json.dumps(header))


def code(rr):
    """The exception code of a pymodbus result (0: a normal response)."""
    return rr.exception_code if rr.isError() else 0


def raw_exception(port, pdu):
    """Sends one raw PDU (for requests pymodbus refuses to build); the exception code, or -1."""
    with socket.create_connection(("127.0.0.1", port), timeout=3) as s:
        s.sendall(struct.pack(">HHHB", 7, 0, len(pdu) + 1, 1) + pdu)
        reply = s.recv(260)
    if len(reply) >= 9 and reply[7] & 0x80:
        return reply[8]
    return -1


def garbage_closes(port):
    """A frame tokio-modbus cannot decode: the server may close this connection (True) or answer."""
    with socket.create_connection(("127.0.0.1", port), timeout=3) as s:
        s.sendall(struct.pack(">HHHB", 9, 0, 3, 1) + bytes([0x83, 0x00]))
        try:
            return s.recv(260) == b""
        except (ConnectionResetError, socket.timeout):
            return True


def action_exceptions(args):
    client = connect(args.port)
    n = decode_header(read_block(client, 0, HEADER))["rim_count"]
    end = RIM + 4 * n
    out = {
        "map_registers": end,
        "read_last": code(client.read_holding_registers(end - 1, count=1)),
        "read_past_end": code(client.read_holding_registers(end - 1, count=2)),
        "read_far": code(client.read_holding_registers(60000, count=10)),
        "write_ready": code(client.write_register(1, 0)),
        "write_job": code(client.write_registers(2, [0, 9])),
        "write_straddling_ack": code(client.write_registers(9, [0, 0])),
        "write_rim": code(client.write_register(RIM, 1)),
        "write_past_end": code(client.write_register(end + 5, 1)),
        "fc1_read_coils": code(client.read_coils(0, count=1)),
        "fc2_read_discrete_inputs": code(client.read_discrete_inputs(0, count=1)),
        "fc4_read_input_registers": code(client.read_input_registers(0, count=1)),
        "fc5_write_coil": code(client.write_coil(0, True)),
        "fc22_mask_write": code(client.mask_write_register(address=8, and_mask=0, or_mask=0)),
        "fc23_read_write": code(client.readwrite_registers(read_address=0, read_count=1, write_address=8, values=[0])),
        "fc43_device_information": code(client.read_device_information()),
    }
    client.close()
    out["read_quantity_0"] = raw_exception(args.port, struct.pack(">BHH", 3, 0, 0))
    out["read_quantity_126"] = raw_exception(args.port, struct.pack(">BHH", 3, 0, 126))
    out["fc65_custom"] = raw_exception(args.port, bytes([0x41, 1, 2]))
    out["garbage_closed"] = garbage_closes(args.port)
    client = connect(args.port)
    out["still_serving"] = code(client.read_holding_registers(0, count=1)) == 0
    client.close()
    print(json.dumps(out))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("action", choices=["read", "expect", "ack", "wait-job", "exceptions"])
    p.add_argument("--port", type=int)
    p.add_argument("--file")
    p.add_argument("--rim-points", type=int, default=72)
    p.add_argument("--part", type=int)
    p.add_argument("--job", type=int)
    p.add_argument("--single", action="store_true")
    p.add_argument("--timeout", type=float, default=10.0)
    args = p.parse_args()
    {"read": action_read, "expect": action_expect, "ack": action_ack, "wait-job": action_wait_job, "exceptions": action_exceptions}[args.action](args)


if __name__ == "__main__":
    main()
