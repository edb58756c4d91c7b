#!/usr/bin/env python3
"""An independent SCIP 2.0 client for Swath's Hokuyo fake: hokuyolx 0.9 from PyPI, not Swath code.

  hokuyolx_client.py --port P [--host H] [--scans N] [--intensity]

Connects as hokuyolx does by default (time sync: %ST, TM0, 10 x TM1, TM2; PP; BM), takes one
GD scan, one GE scan, then an MD (or ME with --intensity) stream of N scans, goes to standby and
prints ONE line of JSON:
  {"params": {model, dmin, dmax, ares, amin, amax, aforw, scan_freq}, "tzero": ms,
   "angles": [...], "single": {"timestamp", "ranges"}, "single_intensity": {"timestamp",
   "ranges", "intensity"}, "stream": [{"timestamp", "pending", "local_ms", "ranges"[, "intensity"]}],
   "state_after": [code, text]}
Timestamps are hokuyolx's: UNIX milliseconds (tzero + device clock). Exit 0 on success, 2 when
hokuyolx raised (the JSON then says {"error": ...}).
"""
import argparse
import json
import sys
import time

from hokuyolx import HokuyoLX


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--host", default="127.0.0.1")
    ap.add_argument("--port", type=int, required=True)
    ap.add_argument("--scans", type=int, default=5)
    ap.add_argument("--intensity", action="store_true")
    a = ap.parse_args()
    try:
        laser = HokuyoLX(addr=(a.host, a.port), timeout=10)
        out = {
            "params": {k: getattr(laser, k) for k in ["model", "dmin", "dmax", "ares", "amin", "amax", "aforw", "scan_freq"]},
            "tzero": laser.tzero,
            "angles": laser.get_angles().tolist(),
        }
        ts, scan = laser.get_dist()
        out["single"] = {"timestamp": int(ts), "ranges": scan.tolist()}
        ts, scan = laser.get_intens()
        out["single_intensity"] = {"timestamp": int(ts), "ranges": scan[:, 0].tolist(), "intensity": scan[:, 1].tolist()}
        stream = []
        gen = laser.iter_intens(scans=a.scans) if a.intensity else laser.iter_dist(scans=a.scans)
        for scan, ts, pending in gen:
            item = {"timestamp": int(ts), "pending": int(pending), "local_ms": time.time() * 1000.0}
            if a.intensity:
                item["ranges"], item["intensity"] = scan[:, 0].tolist(), scan[:, 1].tolist()
            else:
                item["ranges"] = scan.tolist()
            stream.append(item)
        out["stream"] = stream
        laser.standby()
        out["state_after"] = list(laser.laser_state())
        laser.close()
    except Exception as e:  # hokuyolx raises its own exceptions and socket errors
        print(json.dumps({"error": f"{type(e).__name__}: {e}"}))
        return 2
    print(json.dumps(out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
