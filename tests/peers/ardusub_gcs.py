"""A ground station built on pymavlink, flying `aquachat sim-serve --as ardusub` as it would
fly a BlueROV2: it checks the heartbeat, arms, switches to depth hold, dives with the stick,
holds, sends pilot input under a system id ArduSub must ignore, then goes quiet and waits for
ArduSub's pilot-input failsafe to disarm the vehicle.

    python3 ardusub_gcs.py --connect tcp:127.0.0.1:5760

Prints one JSON object with what it saw; exits 1 with a message if a step gets no answer.
"""

import argparse
import json
import os
import sys
import time

os.environ["MAVLINK20"] = "1"
from pymavlink import mavutil  # noqa: E402

mav_ = mavutil.mavlink

ap = argparse.ArgumentParser()
ap.add_argument("--connect", required=True)
args = ap.parse_args()

m = mavutil.mavlink_connection(args.connect, source_system=255, source_component=190,
                               dialect="ardupilotmega")
seen = {}
depth = None
texts = []
last_beat = None


def pump(seconds, pilot=None, as_system=255):
    """Reads for `seconds`, sending pilot input (x, y, z, r) at 10 Hz meanwhile."""
    global depth, last_beat
    end = time.time() + seconds
    next_input = 0.0
    while time.time() < end:
        if pilot is not None and time.time() >= next_input:
            next_input = time.time() + 0.1
            m.mav.srcSystem = as_system
            m.mav.manual_control_send(1, *pilot, 0)
            m.mav.srcSystem = 255
        msg = m.recv_match(blocking=True, timeout=0.02)
        while msg is not None:
            if msg.get_srcSystem() == 1:
                kind = msg.get_type()
                if kind == "HEARTBEAT":
                    last_beat = msg
                elif kind == "VFR_HUD":
                    depth = -msg.alt
                elif kind == "STATUSTEXT":
                    texts.append(msg.text)
                elif kind == "COMMAND_ACK":
                    seen.setdefault("acks", []).append((msg.command, msg.result))
            msg = m.recv_match(blocking=False)


def fail(why):
    print(json.dumps({"failed": why, "seen": seen, "texts": texts}), flush=True)
    sys.exit(1)


beat = m.wait_heartbeat(timeout=10)
if beat is None:
    fail("no heartbeat")
seen["heartbeat"] = {
    "sys": beat.get_srcSystem(), "comp": beat.get_srcComponent(), "type": beat.type,
    "autopilot": beat.autopilot, "status_before_pilot": beat.system_status,
    "mode": beat.custom_mode,
}
neutral = (0, 0, 500, 0)
pump(0.5, neutral)
m.mav.command_long_send(1, 1, mav_.MAV_CMD_COMPONENT_ARM_DISARM, 0, 1, 0, 0, 0, 0, 0, 0)
m.mav.command_long_send(1, 1, mav_.MAV_CMD_DO_SET_MODE, 0, 1, 2, 0, 0, 0, 0, 0)
pump(1.5, neutral)
if last_beat is None:
    fail("no heartbeat after arming")
seen["after_arming"] = {"armed": bool(last_beat.base_mode & 128), "mode": last_beat.custom_mode,
                        "status": last_beat.system_status}
d0 = depth
pump(4.0, (0, 0, 0, 0))  # stick full down
d1 = depth
pump(3.0, neutral)  # depth hold
d2 = depth
pump(2.0, (0, 0, 0, 0), as_system=254)  # not the ground station: ignored
d3 = depth
seen["depths"] = [d0, d1, d2, d3]
pump(5.0)  # silence: ArduSub's pilot-input failsafe
seen["after_silence"] = {"armed": bool(last_beat.base_mode & 128), "status": last_beat.system_status}
seen["texts"] = texts
print(json.dumps(seen), flush=True)
