#!/usr/bin/env python3
"""A stand-in for `swath serve` / `swath robot-sim` that tests the test harness itself
(swath_testdata::cell) without Swath: same command line, same topics, no measuring.

  fake_cell.py serve --broker mqtt://HOST:PORT --scanner-id ID --robot-id RID [ignored ...]
      retains {"mode": "idle", "fake": true} on <ID>/state; answers every command on <ID>/cmd
      with {"id", "ok": true, "result": {"command", "args"}}; malformed JSON gets bad_json, id null.
  fake_cell.py robot-sim --broker mqtt://HOST:PORT --robot-id RID [ignored ...]
      publishes {"X":0,...,"t":ns,"seq":n} on <RID>/state at 50 Hz; answers <RID>/cmd the same way.
Only plain mqtt:// is supported (no embedded broker: `--listen` exits 3 with a message).
"""

import argparse
import json
import sys
import time
from urllib.parse import urlparse

import paho.mqtt.client as mqtt
from paho.mqtt.enums import CallbackAPIVersion


def answer(client, prefix, payload):
    try:
        cmd = json.loads(payload)
        reply = {"id": cmd["id"], "ok": True, "result": {"command": cmd["command"], "args": cmd.get("args", {})}}
    except (ValueError, KeyError, TypeError) as e:
        reply = {"id": None, "ok": False, "error": {"code": "bad_json", "message": str(e)}}
    client.publish(f"{prefix}/reply", json.dumps(reply), qos=1)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("role", choices=["serve", "robot-sim"])
    p.add_argument("--broker")
    p.add_argument("--listen")
    p.add_argument("--scanner-id")
    p.add_argument("--robot-id", required=True)
    opts, _ignored = p.parse_known_args()
    if opts.listen or not opts.broker:
        print("fake_cell.py: no embedded broker here (--listen)", file=sys.stderr, flush=True)
        return 3
    url = urlparse(opts.broker)
    prefix = opts.scanner_id if opts.role == "serve" else opts.robot_id
    client = mqtt.Client(CallbackAPIVersion.VERSION2, client_id=f"fake-{opts.role}-{prefix}")
    client.on_connect = lambda c, _u, _f, _rc, _p: c.subscribe(f"{prefix}/cmd", qos=1)
    client.on_message = lambda c, _u, msg: answer(c, prefix, msg.payload)
    client.connect(url.hostname, url.port or 1883)
    client.loop_start()
    print(f"fake {opts.role} {prefix} on {opts.broker}", flush=True)
    if opts.role == "serve":
        client.publish(f"{prefix}/state", json.dumps({"mode": "idle", "fake": True}), qos=1, retain=True)
    seq = 0
    while True:
        if opts.role == "robot-sim":
            state = {"X": 0.0, "Y": 0.0, "Z": 0.0, "A": 0.0, "B": 0.0, "C": 0.0, "t": time.time_ns(), "seq": seq}
            client.publish(f"{prefix}/state", json.dumps(state), qos=1)
            seq += 1
        time.sleep(0.02)


if __name__ == "__main__":
    sys.exit(main())
