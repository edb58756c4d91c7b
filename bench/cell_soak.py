#!/usr/bin/env python3
"""The networked cell's soak (issue 9): `swath serve` (embedded broker, simulated steel-node
profiler) + `swath robot-sim` + one paho-mqtt client, for SOAK_SECS seconds (default 600), the
capture cycling on and off. Prints throughput, command latency (p50/p99 per command), RSS of both
processes over time, profiler drops and seq gaps; the last line is the same as JSON.

  cargo build --release -p swath-cli
  SOAK_SECS=600 /path/to/venv/bin/python bench/cell_soak.py [--swath target/release/swath]

One cycle: CapturePointCloud start → MoveLinear +60 mm in X at 60 mm/s (the sweep over the part)
→ MoveLinear back → CapturePointCloud stop → ExportPointCloud (PLY, into a temp dir, overwritten)
→ ClearPointCloud → 5 × Status. Every latency is measured here, from just before the publish to
the reply's arrival. The robot's states are checked for seq gaps as this client receives them
(QoS 1); every export's `unposed_profiles` and `seq_gaps` are summed; the scanner's
`dropped_profiles` is read from its retained state at the end. Needs paho-mqtt 2.x (the venv
./scripts/test makes). Exit 1 if a command failed or the soak saw a gap, a drop or an unposed
profile.
"""

import argparse
import json
import os
import shutil
import socket
import subprocess
import sys
import tempfile
import threading
import time
import uuid

import paho.mqtt.client as mqtt
from paho.mqtt.enums import CallbackAPIVersion

SCANNER, ROBOT = "soak-scanner", "soak-robot"


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def rss_mb(pid):
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1]) / 1024.0
    except OSError:
        pass
    return float("nan")


def percentile(values, q):
    if not values:
        return float("nan")
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(q * len(ordered)))]


class Client:
    """One paho connection: replies by id, robot-state seq checks, the latest scanner state."""

    def __init__(self, port):
        self.cond = threading.Condition()
        self.replies = {}
        self.robot_states = 0
        self.robot_bytes = 0
        self.seq_gaps = 0
        self.missing = 0
        self.last_seq = None
        self.scanner_state = None
        self.connected = False
        self.c = mqtt.Client(CallbackAPIVersion.VERSION2, client_id=f"soak-{uuid.uuid4().hex[:8]}")
        self.c.on_connect = self._on_connect
        self.c.on_message = self._on_message
        self.c.on_subscribe = self._on_subscribe
        self.c.connect("127.0.0.1", port, keepalive=30)
        self.c.loop_start()
        deadline = time.monotonic() + 20
        with self.cond:
            # Subscribed, and both devices heard from (so they are subscribed to their commands).
            while not (self.connected and self.robot_states > 0 and self.scanner_state is not None):
                left = deadline - time.monotonic()
                if left <= 0:
                    raise SystemExit("soak: no SUBACK or no device state within 20 s")
                self.cond.wait(left)

    def _on_connect(self, c, _u, _f, rc, _p):
        # Nagle's algorithm on this client's socket would add ~40 ms to every command (the
        # devices' own links set TCP_NODELAY); the soak measures the cell, not that.
        c.socket().setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
        c.subscribe([(f"{SCANNER}/reply", 1), (f"{ROBOT}/reply", 1), (f"{SCANNER}/state", 1), (f"{ROBOT}/state", 1)])

    def _on_subscribe(self, _c, _u, _mid, _codes, _p):
        with self.cond:
            self.connected = True
            self.cond.notify_all()

    def _on_message(self, _c, _u, msg):
        now = time.perf_counter()
        if msg.topic == f"{ROBOT}/state":
            try:
                seq = json.loads(msg.payload).get("seq")
            except ValueError:
                seq = None
            with self.cond:
                self.robot_states += 1
                self.robot_bytes += len(msg.payload)
                self.cond.notify_all()
                if seq is not None and self.last_seq is not None and seq != self.last_seq + 1:
                    if seq > self.last_seq + 1:
                        self.seq_gaps += 1
                        self.missing += seq - self.last_seq - 1
                if seq is not None:
                    self.last_seq = seq
            return
        try:
            body = json.loads(msg.payload)
        except ValueError:
            return
        with self.cond:
            if msg.topic == f"{SCANNER}/state":
                self.scanner_state = body
            else:
                self.replies[body.get("id")] = (now, body)
            self.cond.notify_all()

    def call(self, device, command, args, timeout=60.0):
        """(latency ms, reply)."""
        cid = uuid.uuid4().hex
        payload = json.dumps({"command": command, "id": cid, "args": args})
        t0 = time.perf_counter()
        self.c.publish(f"{device}/cmd", payload, qos=1)
        deadline = time.monotonic() + timeout
        with self.cond:
            while cid not in self.replies:
                left = deadline - time.monotonic()
                if left <= 0:
                    raise SystemExit(f"soak: no reply to {command} from {device} within {timeout} s")
                self.cond.wait(left)
            t1, reply = self.replies.pop(cid)
        return (t1 - t0) * 1e3, reply


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    target = os.environ.get("CARGO_TARGET_DIR", os.path.join(root, "target"))
    p.add_argument("--swath", default=os.path.join(target, "release", "swath"))
    p.add_argument("--secs", type=float, default=float(os.environ.get("SOAK_SECS", "600")))
    p.add_argument("--rss-every", type=float, default=30.0, help="seconds between RSS samples")
    p.add_argument("--mosquitto", action="store_true",
                   help="run the cell on a Mosquitto of the soak (set_tcp_nodelay true) instead of the embedded broker")
    opts = p.parse_args()
    if not os.path.isfile(opts.swath):
        raise SystemExit(f"soak: {opts.swath} is missing: cargo build --release -p swath-cli (or --swath PATH)")

    work = tempfile.mkdtemp(prefix="swath-soak-")
    port = free_port()
    logs = open(os.path.join(work, "devices.log"), "w")
    broker = None
    if opts.mosquitto:
        conf = os.path.join(work, "mosquitto.conf")
        with open(conf, "w") as f:
            f.write(f"listener {port} 127.0.0.1\nallow_anonymous true\npersistence false\nset_tcp_nodelay true\n")
        binary = shutil.which("mosquitto") or "/usr/sbin/mosquitto"
        broker = subprocess.Popen([binary, "-c", conf], stdout=logs, stderr=subprocess.STDOUT)
        time.sleep(0.5)
        where = ["--broker", f"mqtt://127.0.0.1:{port}"]
    else:
        where = ["--listen", f"127.0.0.1:{port}"]
    serve = subprocess.Popen(
        [opts.swath, "serve", *where, "--scanner-id", SCANNER, "--robot-id", ROBOT, "--scene", "steel-node", "--spill-dir", work],
        stdout=logs, stderr=subprocess.STDOUT)
    robot = None
    try:
        deadline = time.monotonic() + 30
        while True:
            try:
                socket.create_connection(("127.0.0.1", port), timeout=0.2).close()
                break
            except OSError:
                if serve.poll() is not None or time.monotonic() > deadline:
                    raise SystemExit(f"soak: serve did not listen on {port} (log: {logs.name})")
                time.sleep(0.05)
        robot = subprocess.Popen([opts.swath, "robot-sim", "--broker", f"mqtt://127.0.0.1:{port}", "--robot-id", ROBOT],
                                 stdout=logs, stderr=subprocess.STDOUT)
        client = Client(port)
        _, status = client.call(ROBOT, "Status", {})
        home = status["result"]["cell"]["frames"]["home_base_from_tcp"]["kuka"]
        out = dict(home, X=home["X"] + 60.0)
        time.sleep(2.0)  # the pose stream reaches the scanner
        latencies = {}
        failures = []
        rss = []
        cycles = profiles = points = unposed = export_gaps = 0
        capture_s = 0.0
        began = time.monotonic()
        states0 = client.robot_states
        next_rss = 0.0

        def call(device, command, args):
            ms, reply = client.call(device, command, args)
            latencies.setdefault(command, []).append(ms)
            if not reply.get("ok"):
                failures.append({"command": command, "reply": reply})
            return reply

        while time.monotonic() - began < opts.secs:
            elapsed = time.monotonic() - began
            if elapsed >= next_rss:
                rss.append((round(elapsed), round(rss_mb(serve.pid), 1), round(rss_mb(robot.pid), 1)))
                next_rss += opts.rss_every
            t_on = time.monotonic()
            call(SCANNER, "CapturePointCloud", {"action": "start"})
            call(ROBOT, "MoveLinear", {"target": out, "speed_mm_s": 60.0})
            call(ROBOT, "MoveLinear", {"target": home, "speed_mm_s": 60.0})
            call(SCANNER, "CapturePointCloud", {"action": "stop"})
            capture_s += time.monotonic() - t_on
            exported = call(SCANNER, "ExportPointCloud", {"dir": os.path.join(work, "export"), "formats": ["ply"]})
            r = exported.get("result") or {}
            profiles += r.get("profiles", 0)
            points += r.get("points", 0)
            unposed += r.get("unposed_profiles", 0)
            export_gaps += r.get("seq_gaps", 0)
            call(SCANNER, "ClearPointCloud", {})
            for _ in range(5):
                call(SCANNER, "Status", {})
            cycles += 1
            if failures:
                break
        wall = time.monotonic() - began
        rss.append((round(wall), round(rss_mb(serve.pid), 1), round(rss_mb(robot.pid), 1)))
        _, final = client.call(SCANNER, "Status", {})
        state = final["result"]["state"]
        all_ms = [v for vs in latencies.values() for v in vs]
        report = {
            "broker": "mosquitto" if opts.mosquitto else "embedded",
            "secs": round(wall, 1),
            "cycles": cycles,
            "profiles_exported": profiles,
            "points_exported": points,
            "profiles_per_s_capturing": round(profiles / capture_s, 1) if capture_s else None,
            "points_per_s_wall": round(points / wall),
            "robot_states_per_s": round((client.robot_states - states0) / wall, 2),
            "commands": len(all_ms),
            "latency_ms": {name: {"n": len(v), "p50": round(percentile(v, 0.5), 2), "p99": round(percentile(v, 0.99), 2)}
                           for name, v in sorted(latencies.items())},
            "rss_mb": [{"t_s": t, "serve": s, "robot_sim": r} for t, s, r in rss],
            "dropped_profiles": state.get("dropped_profiles"),
            "robot_seq_gaps_seen": client.seq_gaps,
            "robot_states_missing": client.missing,
            "export_seq_gaps": export_gaps,
            "export_unposed_profiles": unposed,
            "reconnects": state.get("reconnects"),
            "failures": failures[:3],
        }
        print(f"soak ({report['broker']} broker): {report['secs']} s, {cycles} capture cycles, {profiles} profiles / {points} points exported")
        print(f"throughput: {report['profiles_per_s_capturing']} profiles/s while capturing, "
              f"{report['points_per_s_wall']} points/s over the soak, {report['robot_states_per_s']} robot states/s")
        for name, l in report["latency_ms"].items():
            print(f"latency {name}: n {l['n']}, p50 {l['p50']} ms, p99 {l['p99']} ms")
        print("RSS MB (t s: serve / robot-sim): " + ", ".join(f"{t}: {s} / {r}" for t, s, r in rss))
        print(f"drops: {report['dropped_profiles']} profiles; seq gaps: {client.seq_gaps} in the robot states seen "
              f"({client.missing} missing), {export_gaps} in the exports; {unposed} unposed; "
              f"{report['reconnects']} reconnects; {len(failures)} failed commands")
        print(json.dumps(report))
        bad = failures or client.seq_gaps or export_gaps or unposed or (report["dropped_profiles"] or 0)
        return 1 if bad else 0
    finally:
        for proc in (robot, serve, broker):
            if proc is not None:
                proc.kill()
                proc.wait()
        logs.close()
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
