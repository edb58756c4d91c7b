#!/usr/bin/env python3
"""An independent MQTT client for Swath's networked-cell tests (paho-mqtt 2.x, not Swath code).

Every sub-command connects, does one thing, prints ONE line of JSON on stdout and exits:
exit 0 when it did what was asked, 2 when the broker refused the connection or it timed out
(the JSON then says why: {"error": ..., "detail": ...}), 1 on bad usage.

  command --topic-prefix ID --command NAME [--args JSON] [--id ID] [--repeat N]
      publish {"command", "id", "args"} on <ID>/cmd (QoS 1), print the reply with that id from
      <ID>/reply. With --repeat N: N commands one after the other (ids <id>-0 ...), printing
      {"replies": [...], "latency_ms": {"min", "median", "p95", "max", "mean"}} — each latency from
      just before the publish to the reply's arrival, measured here.
  state --topic-prefix ID
      print the retained <ID>/state (the first message on that topic).
  raw --topic T --payload BYTES [--wait-topic W]
      publish BYTES as they are (malformed JSON tests); with --wait-topic print the first message
      on W (subscribed before publishing), else {"published": true, "reason_code": n}.
  sub --topic T [--topic T2 ...] [--count N] [--listen S] [--summary]
      subscribe, print {"granted": [reason codes], "messages": [{"topic", "payload"}]} after N
      messages or S seconds. With --summary, instead of the messages: {"granted", "seconds",
      "topics": {topic: {"count", "bytes", "rate_hz"}}, "count", "rate_hz"} (the time counted
      from the SUBACK, retained messages included).
  pub --topic T [--topic T2 ...] --payload BYTES [--retain]
      publish at QoS 1 on each topic in turn, print {"published": true, "reason_code": n} (n is
      the last PUBACK's reason code, MQTT 5 only: 0 accepted, 16 accepted but nobody subscribed,
      135 not authorised; always 0 in 3.1.1).

Connection options (all sub-commands): --host --port --username --password --ca FILE (TLS,
verifying the broker against that CA) --protocol 311|5 --client-id --timeout S; --session NAME
connects as client NAME with a persistent session (clean session off, MQTT 3.1.1): the broker
keeps its subscriptions and queues QoS 1 messages for it while it is away.
Payloads are printed as text when they are UTF-8, else as {"hex": ...}.
"""

import argparse
import json
import sys
import threading
import time
import uuid

import paho.mqtt.client as mqtt
from paho.mqtt.enums import CallbackAPIVersion


class Refused(Exception):
    """The broker refused or never answered."""

    def __init__(self, error, detail):
        super().__init__(f"{error}: {detail}")
        self.error = error
        self.detail = detail


def text(payload):
    try:
        return payload.decode("utf-8")
    except UnicodeDecodeError:
        return {"hex": payload.hex()}


class Session:
    """A connected paho client that collects messages and acknowledgements."""

    def __init__(self, opts):
        self.opts = opts
        protocol = mqtt.MQTTv5 if opts.protocol == "5" else mqtt.MQTTv311
        if opts.session:
            self.client = mqtt.Client(
                CallbackAPIVersion.VERSION2, client_id=opts.session, protocol=mqtt.MQTTv311, clean_session=False
            )
        else:
            self.client = mqtt.Client(
                CallbackAPIVersion.VERSION2,
                client_id=opts.client_id or f"paho-{uuid.uuid4().hex[:12]}",
                protocol=protocol,
            )
        if opts.username is not None:
            self.client.username_pw_set(opts.username, opts.password)
        if opts.ca is not None:
            self.client.tls_set(ca_certs=opts.ca)
        self.cond = threading.Condition()
        self.connack = None
        self.messages = []
        self.subacks = {}
        self.pubacks = {}
        self.client.on_connect = self._on_connect
        self.client.on_message = self._on_message
        self.client.on_subscribe = self._on_subscribe
        self.client.on_publish = self._on_publish
        self.client.on_disconnect = self._on_disconnect
        self.deadline = time.monotonic() + opts.timeout

    def _on_connect(self, _c, _u, _flags, reason_code, _props):
        with self.cond:
            self.connack = reason_code
            self.cond.notify_all()

    def _on_disconnect(self, _c, _u, _flags, reason_code, _props):
        with self.cond:
            if self.connack is None:
                self.connack = reason_code
            self.cond.notify_all()

    def _on_message(self, _c, _u, msg):
        with self.cond:
            self.messages.append((msg.topic, msg.payload, msg.retain))
            self.cond.notify_all()

    def _on_subscribe(self, _c, _u, mid, reason_codes, _props):
        with self.cond:
            self.subacks[mid] = [rc.value for rc in reason_codes]
            self.cond.notify_all()

    def _on_publish(self, _c, _u, mid, reason_code, _props):
        with self.cond:
            self.pubacks[mid] = reason_code.value
            self.cond.notify_all()

    def wait(self, predicate, what):
        """Wait (under the lock) until predicate() is true; Refused on the deadline."""
        with self.cond:
            while not predicate():
                left = self.deadline - time.monotonic()
                if left <= 0:
                    raise Refused("timeout", f"no {what} within {self.opts.timeout} s")
                self.cond.wait(left)

    def connect(self):
        try:
            self.client.connect(self.opts.host, self.opts.port, keepalive=30)
        except Exception as e:  # refused socket, TLS handshake failure, bad name
            raise Refused("connect_failed", f"{type(e).__name__}: {e}") from e
        self.client.loop_start()
        self.wait(lambda: self.connack is not None, "CONNACK")
        if self.connack.is_failure:
            raise Refused("connection_refused", f"{self.connack} (reason code {self.connack.value})")

    def subscribe(self, topics):
        result, mid = self.client.subscribe([(t, 1) for t in topics])
        if result != mqtt.MQTT_ERR_SUCCESS:
            raise Refused("subscribe_failed", mqtt.error_string(result))
        self.wait(lambda: mid in self.subacks, "SUBACK")
        return self.subacks[mid]

    def publish(self, topic, payload, retain=False):
        info = self.client.publish(topic, payload, qos=1, retain=retain)
        if info.rc != mqtt.MQTT_ERR_SUCCESS:
            raise Refused("publish_failed", mqtt.error_string(info.rc))
        self.wait(lambda: info.mid in self.pubacks, "PUBACK")
        return self.pubacks[info.mid]

    def first_on(self, topic, accept=lambda _p: True):
        """The first message on topic whose payload passes accept."""
        found = []

        def look():
            for t, p, _r in self.messages:
                if t == topic and accept(p):
                    found.append(p)
                    return True
            return False

        self.wait(look, f"message on {topic}")
        return found[0]

    def close(self):
        self.client.disconnect()
        self.client.loop_stop()


def reply_with_id(wanted):
    def accept(payload):
        try:
            return json.loads(payload).get("id") == wanted
        except (ValueError, AttributeError):
            return False

    return accept


def run(opts):
    s = Session(opts)
    s.connect()
    try:
        if opts.action == "command":
            base = opts.id or uuid.uuid4().hex
            s.subscribe([f"{opts.topic_prefix}/reply"])
            replies, latencies = [], []
            for i in range(opts.repeat or 1):
                cid = base if not opts.repeat else f"{base}-{i}"
                body = {"command": opts.command, "id": cid, "args": json.loads(opts.args)}
                t0 = time.perf_counter()
                s.publish(f"{opts.topic_prefix}/cmd", json.dumps(body).encode())
                reply = s.first_on(f"{opts.topic_prefix}/reply", reply_with_id(cid))
                latencies.append((time.perf_counter() - t0) * 1e3)
                replies.append(json.loads(reply))
            if not opts.repeat:
                return replies[0]
            ordered = sorted(latencies)
            return {
                "replies": replies,
                "latency_ms": {
                    "min": ordered[0],
                    "median": ordered[len(ordered) // 2],
                    "p95": ordered[min(len(ordered) - 1, int(0.95 * len(ordered)))],
                    "max": ordered[-1],
                    "mean": sum(ordered) / len(ordered),
                },
            }
        if opts.action == "state":
            s.subscribe([f"{opts.topic_prefix}/state"])
            return json.loads(s.first_on(f"{opts.topic_prefix}/state"))
        if opts.action == "raw":
            if opts.wait_topic:
                s.subscribe([opts.wait_topic])
            rc = s.publish(opts.topic, opts.payload.encode())
            if not opts.wait_topic:
                return {"published": True, "reason_code": rc}
            got = s.first_on(opts.wait_topic)
            try:
                return json.loads(got)
            except ValueError:
                return {"topic": opts.wait_topic, "payload": text(got)}
        if opts.action == "sub":
            granted = s.subscribe(opts.topic)
            t0 = time.monotonic()
            end = t0 + opts.listen
            with s.cond:
                while len(s.messages) < opts.count and time.monotonic() < end:
                    s.cond.wait(max(0.0, end - time.monotonic()))
                msgs = list(s.messages)
            if opts.summary:
                seconds = time.monotonic() - t0
                topics = {}
                for t, p, _r in msgs:
                    entry = topics.setdefault(t, {"count": 0, "bytes": 0})
                    entry["count"] += 1
                    entry["bytes"] += len(p)
                for entry in topics.values():
                    entry["rate_hz"] = entry["count"] / seconds
                return {
                    "granted": granted,
                    "seconds": seconds,
                    "topics": topics,
                    "count": len(msgs),
                    "rate_hz": len(msgs) / seconds,
                }
            return {
                "granted": granted,
                "messages": [{"topic": t, "payload": text(p), "retain": r} for t, p, r in msgs],
            }
        if opts.action == "pub":
            for topic in opts.topic:
                rc = s.publish(topic, opts.payload.encode(), retain=opts.retain)
            return {"published": True, "reason_code": rc}
    finally:
        s.close()
    raise AssertionError(opts.action)


def parser():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--host", default="127.0.0.1")
    p.add_argument("--port", type=int, default=1883)
    p.add_argument("--username")
    p.add_argument("--password")
    p.add_argument("--ca", help="CA file: connect with TLS and verify the broker against it")
    p.add_argument("--protocol", choices=["311", "5"], default="311")
    p.add_argument("--client-id")
    p.add_argument("--session", help="client id of a persistent session (clean session off)")
    p.add_argument("--timeout", type=float, default=10.0, help="seconds for the whole exchange")
    sub = p.add_subparsers(dest="action", required=True)
    c = sub.add_parser("command")
    c.add_argument("--topic-prefix", required=True)
    c.add_argument("--command", required=True)
    c.add_argument("--args", default="{}")
    c.add_argument("--id")
    c.add_argument("--repeat", type=int, help="send N commands in turn and time each")
    s = sub.add_parser("state")
    s.add_argument("--topic-prefix", required=True)
    r = sub.add_parser("raw")
    r.add_argument("--topic", required=True)
    r.add_argument("--payload", required=True)
    r.add_argument("--wait-topic")
    b = sub.add_parser("sub")
    b.add_argument("--topic", action="append", required=True)
    b.add_argument("--count", type=int, default=1)
    b.add_argument("--listen", type=float, default=2.0, help="seconds to listen at most")
    b.add_argument("--summary", action="store_true", help="counts and rates per topic, not the messages")
    u = sub.add_parser("pub")
    u.add_argument("--topic", action="append", required=True)
    u.add_argument("--payload", required=True)
    u.add_argument("--retain", action="store_true")
    return p


def main():
    opts = parser().parse_args()
    if opts.action == "command":
        try:
            json.loads(opts.args)
        except ValueError as e:
            print(json.dumps({"error": "bad_usage", "detail": f"--args is not JSON: {e}"}))
            return 1
    try:
        out = run(opts)
    except Refused as e:
        print(json.dumps({"error": e.error, "detail": e.detail}))
        return 2
    print(json.dumps(out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
