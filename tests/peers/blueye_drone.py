"""A fake Blueye drone built on Blueye's own `blueye.protocol` package and pyzmq, to test a
client against messages nobody here encoded: it serves `GET /diagnostics/drone_info` on port
80 and the three ZeroMQ ports (PUB 5555 telemetry, REP 5556 requests, SUB 5557 control) on
one loopback address, answers requests as a drone does, publishes depth and attitude, and
records what the client sends.

    python3 blueye_drone.py --address 127.0.0.3 --seconds 10 [--app-in-control]
        [--silent-at T --silent-for D] [--takeover-at T]

Prints `ready` once listening, and one JSON object at the end. Port 80 needs root (or
CAP_NET_BIND_SERVICE); a loopback address of its own keeps it from anything else on 80.
"""

import argparse
import http.server
import json
import math
import sys
import threading
import time

import blueye.protocol as bp
import zmq

ap = argparse.ArgumentParser()
ap.add_argument("--address", required=True)
ap.add_argument("--seconds", type=float, default=10.0)
ap.add_argument("--depth", type=float, default=3.0)
ap.add_argument("--yaw", type=float, default=-90.0)
ap.add_argument("--app-in-control", action="store_true")
ap.add_argument("--silent-at", type=float)
ap.add_argument("--silent-for", type=float, default=3.0)
ap.add_argument("--takeover-at", type=float)
args = ap.parse_args()

t0 = time.time()
report = {"http": [], "requests": [], "controls": [], "events": {}, "t0_unix": t0}
APP = bp.ClientInfo(type_="Blueye App", version="3.10", device_type="Tablet", name="pilot's tablet")
clients = {}  # id -> ClientInfo, in connection order
state = {"next_id": 1, "in_control": 0}
if args.app_in_control:
    clients[1] = APP
    state["in_control"] = 1
    state["next_id"] = 2


def now():
    return time.time() - t0


def silent():
    s = args.silent_at
    return s is not None and s <= now() < s + args.silent_for


class Http(http.server.BaseHTTPRequestHandler):
    def do_GET(self):
        report["http"].append({"t": round(now(), 3), "path": self.path})
        if self.path == "/diagnostics/drone_info":
            body = json.dumps({
                "sw_version": "4.4.1-scarthgap-master", "serial_number": "BYEDP000042",
                "hardware_id": "0123456789abcdef", "features": "", "model_name": "X3",
                "manufacturer": "Blueye Robotics",
            }).encode()
            self.send_response(200)
            self.send_header("Content-Type", "application/json")
            self.send_header("Content-Length", str(len(body)))
            self.end_headers()
            self.wfile.write(body)
        else:
            self.send_response(404)
            self.end_headers()

    def log_message(self, *a):
        pass


web = http.server.ThreadingHTTPServer((args.address, 80), Http)
threading.Thread(target=web.serve_forever, daemon=True).start()
ctx = zmq.Context()
pub = ctx.socket(zmq.PUB)
pub.bind(f"tcp://{args.address}:5555")
rep = ctx.socket(zmq.REP)
rep.bind(f"tcp://{args.address}:5556")
sub = ctx.socket(zmq.SUB)
sub.bind(f"tcp://{args.address}:5557")
sub.setsockopt_string(zmq.SUBSCRIBE, "")
print("ready", flush=True)


def full(m):
    return m._pb.DESCRIPTOR.full_name


def send(sock, m):
    sock.send_multipart([full(m).encode(), type(m).serialize(m)])


def listed():
    return [bp.ConnectedClient(client_id=k, client_info=v) for k, v in clients.items()]


def answer(frames):
    name = frames[0].decode().replace("blueye.protocol.", "")
    req = getattr(bp, name).deserialize(frames[1])
    entry = {"t": round(now(), 3), "name": name}
    if name == "PingReq":
        send(rep, bp.PingRep())
    elif name == "ConnectClientReq":
        cid = state["next_id"]
        state["next_id"] += 1
        clients[cid] = req.client_info
        entry["type"] = req.client_info.type_
        entry["client"] = cid
        if not state["in_control"] and not req.client_info.is_observer:
            state["in_control"] = cid
        send(rep, bp.ConnectClientRep(client_id=cid, client_id_in_control=state["in_control"],
                                      connected_clients=listed()))
    elif name == "DisconnectClientReq":
        entry["client"] = req.client_id
        clients.pop(req.client_id, None)
        if state["in_control"] == req.client_id:
            rest = [c for c, v in clients.items() if not v.is_observer]
            state["in_control"] = rest[0] if rest else 0
        send(rep, bp.DisconnectClientRep(client_id_in_control=state["in_control"],
                                         connected_clients=listed()))
    elif name == "SyncTimeReq":
        send(rep, bp.SyncTimeRep(success=True))
    elif name == "SetPubFrequencyReq":
        entry["message"] = req.message_type
        entry["hz"] = req.frequency
        send(rep, bp.SetPubFrequencyRep(success=True))
    else:
        send(rep, bp.GetTelemetryRep())
    report["requests"].append(entry)


poller = zmq.Poller()
poller.register(rep, zmq.POLLIN)
poller.register(sub, zmq.POLLIN)
next_fast = next_slow = 0.0
while now() < args.seconds:
    t = now()
    if args.takeover_at is not None and t >= args.takeover_at and "takeover" not in report["events"]:
        # The pilot's app connects and takes control.
        clients[99] = APP
        state["in_control"] = 99
        report["events"]["takeover"] = t
        next_slow = t
    for key, at in (("silent", args.silent_at), ("back", (args.silent_at or 0) + args.silent_for)):
        if args.silent_at is not None and t >= at and key not in report["events"]:
            report["events"][key] = t
    events = dict(poller.poll(5))
    if rep in events and not silent():
        answer(rep.recv_multipart())
    if sub in events:
        frames = sub.recv_multipart()
        name = frames[0].decode().replace("blueye.protocol.", "")
        entry = {"t": round(now(), 3), "name": name}
        m = getattr(bp, name).deserialize(frames[1])
        if name == "MotionInputCtrl":
            mi = m.motion_input
            entry.update(surge=mi.surge, sway=mi.sway, heave=mi.heave, yaw=mi.yaw)
        elif name == "WatchdogCtrl":
            entry["client"] = m.client_id
        report["controls"].append(entry)
    if silent():
        continue
    if t >= next_fast:
        next_fast = t + 0.05
        # A swell moves it: the client's controller has something to do.
        send(pub, bp.DepthTel(depth=bp.Depth(value=args.depth + 0.2 * math.sin(t))))
        send(pub, bp.AttitudeTel(attitude=bp.Attitude(roll=1.0, pitch=-2.0, yaw=args.yaw)))
    if t >= next_slow:
        next_slow = t + 1.0
        send(pub, bp.BatteryTel(battery=bp.Battery(voltage=16.1, level=0.82, temperature=21.0)))
        send(pub, bp.ControlModeTel(state=bp.ControlMode()))
        send(pub, bp.ConnectedClientsTel(client_id_in_control=state["in_control"],
                                         connected_clients=listed()))

web.shutdown()
json.dump(report, sys.stdout)
print(flush=True)
