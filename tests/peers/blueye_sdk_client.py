"""Blueye's official SDK (`blueye.sdk`) flying `aquachat sim-serve --as blueye`, as it would fly
a drone: connect (taking control), read depth and heading, push the thrusters down, then turn
clockwise, and disconnect.

    python3 blueye_sdk_client.py --address 127.0.0.2

Prints one JSON object with what it read.
"""

import argparse
import json
import time

import blueye.sdk

ap = argparse.ArgumentParser()
ap.add_argument("--address", required=True)
args = ap.parse_args()

drone = blueye.sdk.Drone(ip=args.address, timeout=5, disconnect_other_clients=True)
seen = {
    "connected": drone.connected,
    "in_control": drone.in_control,
    "serial": drone.serial_number,
    "software": drone.software_version_short,
}


def settle():
    time.sleep(0.3)
    return drone.get_depth(), drone.get_pose()["yaw"]


seen["start"] = settle()
drone.motion.send_thruster_setpoint(0.0, 0.0, 0.6, 0.0)  # heave: positive is down
time.sleep(3.0)
drone.motion.send_thruster_setpoint(0.0, 0.0, 0.0, 0.0)
seen["after_heave"] = settle()
# Yaw: positive is clockwise, so the heading (0..360 from the SDK) rises; summed in small
# steps, each wrapped, so a turn past north counts right.
drone.motion.send_thruster_setpoint(0.0, 0.0, 0.0, 0.1)
turned, last = 0.0, drone.get_pose()["yaw"]
for _ in range(15):
    time.sleep(0.1)
    yaw = drone.get_pose()["yaw"]
    turned += (yaw - last + 180.0) % 360.0 - 180.0
    last = yaw
drone.motion.send_thruster_setpoint(0.0, 0.0, 0.0, 0.0)
seen["turned_deg"] = turned
seen["battery"] = drone.battery.get_state_of_charge()
seen["client_in_control"] = drone.get_client_in_control()
seen["client_id"] = drone.client_id
drone.disconnect()
print(json.dumps(seen), flush=True)
