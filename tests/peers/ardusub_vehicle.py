"""A fake ArduSub vehicle built on pymavlink, to test a ground station against a peer we did
not write: it says what a BlueROV2's autopilot says (heartbeat as a submarine, attitude,
depth, battery), answers commands as ArduSub does, and records what the ground station sends.

    python3 ardusub_vehicle.py --seconds 10 [--silent-at T --silent-for D] [--surface-at T] [--garbage] [--serial]

It listens on a free UDP port of 127.0.0.1 and prints `ready <port>` once bound, or with
`--serial` on a pseudo-terminal, as a flight controller on USB, and prints `ready <device>`;
at the end it prints one JSON object: every heartbeat, pilot input and command it received
(with the time since it started), and when its own scripted events happened.
"""

import argparse
import json
import os
import select
import sys
import time
import tty

# pymavlink speaks MAVLink 1 until it hears 2 unless told; ArduSub speaks 2.
os.environ["MAVLINK20"] = "1"
from pymavlink import mavutil  # noqa: E402

mav_ = mavutil.mavlink

ap = argparse.ArgumentParser()
ap.add_argument("--seconds", type=float, default=10.0)
ap.add_argument("--depth", type=float, default=2.0)
ap.add_argument("--yaw", type=float, default=1.2)
ap.add_argument("--silent-at", type=float)
ap.add_argument("--silent-for", type=float, default=3.0)
ap.add_argument("--surface-at", type=float)
ap.add_argument("--garbage", action="store_true")
ap.add_argument("--serial", action="store_true")
args = ap.parse_args()


class Pty:
    """A serial line: the far end of a pseudo-terminal whose near end the ground station
    opens as its device. Speaks pymavlink's MAVLink over the raw bytes."""

    def __init__(self):
        self.master, self.slave = os.openpty()
        tty.setraw(self.master)
        tty.setraw(self.slave)
        self.device = os.ttyname(self.slave)
        self.mav = mavutil.mavlink.MAVLink(self, srcSystem=1, srcComponent=1)
        self.mav.robust_parsing = True
        self.pending = []

    def write(self, data):
        os.write(self.master, data)

    def recv_match(self, blocking=False, timeout=None):
        if not self.pending:
            ready, _, _ = select.select([self.master], [], [], timeout if blocking else 0)
            if ready:
                self.pending.extend(self.mav.parse_buffer(os.read(self.master, 4096)) or [])
        return self.pending.pop(0) if self.pending else None


if args.serial:
    mavutil.set_dialect("ardupilotmega")
    m = Pty()
    print("ready", m.device, flush=True)
else:
    m = mavutil.mavlink_connection(
        "udpin:127.0.0.1:0", source_system=1, source_component=1, dialect="ardupilotmega"
    )
    print("ready", m.port.getsockname()[1], flush=True)

t0 = time.time()
armed = False
mode = 19  # MANUAL, as ArduSub boots
report = {
    "heartbeats": [],
    "manual": [],
    "commands": [],
    "events": {},
    "t0_unix": t0,
}
# Another system on the same wire (a second vehicle): the ground station must not take its
# attitude for ours.
other = mavutil.mavlink.MAVLink(None, srcSystem=2, srcComponent=1)
other.robust_parsing = True


def now():
    return time.time() - t0


def silent():
    s = args.silent_at
    return s is not None and s <= now() < s + args.silent_for


next_beat = next_att = next_sys = next_junk = 0.0
while now() < args.seconds:
    t = now()
    ms = int(t * 1000)
    if args.surface_at is not None and t >= args.surface_at and "surface" not in report["events"]:
        # ArduSub's leak failsafe with FS_LEAK_ENABLE = 2: SURFACE by itself, and says why.
        mode = 9
        report["events"]["surface"] = t
        m.mav.statustext_send(mav_.MAV_SEVERITY_CRITICAL, b"Leak Detected")
        next_beat = t
    if args.silent_at is not None and t >= args.silent_at and "silent" not in report["events"]:
        report["events"]["silent"] = t
    if (
        args.silent_at is not None
        and t >= args.silent_at + args.silent_for
        and "back" not in report["events"]
    ):
        report["events"]["back"] = t
    if not silent():
        if t >= next_beat:
            next_beat = t + 1.0
            base = 81 | (128 if armed else 0)
            m.mav.heartbeat_send(
                mav_.MAV_TYPE_SUBMARINE, mav_.MAV_AUTOPILOT_ARDUPILOTMEGA, base, mode,
                mav_.MAV_STATE_ACTIVE if armed else mav_.MAV_STATE_STANDBY,
            )
        if t >= next_att:
            next_att = t + 0.05
            m.mav.attitude_send(ms, 0.01, -0.02, args.yaw, 0.0, 0.0, 0.0)
            m.mav.vfr_hud_send(0.0, 0.0, int(args.yaw * 57.3) % 360, 50, -args.depth, 0.0)
        if t >= next_sys:
            next_sys = t + 0.5
            m.mav.sys_status_send(0, 0, 0, 0, 15800, -1, 87, 0, 0, 0, 0, 0, 0)
        if args.garbage and t >= next_junk:
            next_junk = t + 0.25
            good = m.mav.statustext_encode(mav_.MAV_SEVERITY_INFO, b"crc test").pack(m.mav)
            bad = bytearray(good)
            bad[-1] ^= 0xFF
            m.write(b"\x00\x11garbage\xfd\x09" + bytes(bad))
            m.write(other.attitude_encode(ms, 0.5, 0.5, 3.0, 0, 0, 0).pack(other))
            m.write(other.heartbeat_encode(12, 3, 209, 9, 4).pack(other))
            # A message id no dialect has (checksum unknowable).
            m.write(b"\xfd\x02\x00\x00\x07\x01\x01\x39\x30\x00\xaa\xbb\x12\x34")
    msg = m.recv_match(blocking=True, timeout=0.01)
    while msg is not None:
        kind = msg.get_type()
        src = (msg.get_srcSystem(), msg.get_srcComponent())
        tm = round(now(), 3)
        if kind == "HEARTBEAT":
            report["heartbeats"].append(
                {"t": tm, "sys": src[0], "comp": src[1], "type": msg.type, "autopilot": msg.autopilot}
            )
        elif kind == "MANUAL_CONTROL":
            report["manual"].append(
                {"t": tm, "sys": src[0], "target": msg.target, "x": msg.x, "y": msg.y,
                 "z": msg.z, "r": msg.r, "buttons": msg.buttons}
            )
        elif kind == "COMMAND_LONG":
            report["commands"].append(
                {"t": tm, "sys": src[0], "command": msg.command, "p1": msg.param1, "p2": msg.param2}
            )
            if not silent():
                if msg.command == mav_.MAV_CMD_COMPONENT_ARM_DISARM:
                    armed = msg.param1 == 1
                elif msg.command == mav_.MAV_CMD_DO_SET_MODE:
                    mode = int(msg.param2)
                    next_beat = now()
                m.mav.command_ack_send(
                    msg.command, mav_.MAV_RESULT_ACCEPTED, 0, 0, src[0], src[1]
                )
        msg = m.recv_match(blocking=False)

json.dump(report, sys.stdout)
print(flush=True)
