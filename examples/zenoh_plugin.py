"""An out-of-process AquaChat plugin: any Zenoh client that speaks the JSON topics is one.

It watches the vehicle's navigation and sends the operator a command, with nothing but the
`eclipse-zenoh` package from PyPI:

    pip install eclipse-zenoh
    aquachat run config/distributed.toml --host vehicle &
    aquachat run config/distributed.toml --host topside &
    python3 examples/zenoh_plugin.py "go back to the base"

Every topic is `aquachat/<deployment>/<vehicle>/<topic>`, its payload the message's JSON
(Zenoh encoding application/json); `aquachat check config/distributed.toml --graph` lists them.
"""

import argparse
import json
import threading
import time

import zenoh

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("command", help="what the operator would say")
parser.add_argument("--connect", default="tcp/127.0.0.1:7448", help="the vehicle's endpoint")
parser.add_argument("--prefix", default="aquachat/distributed/rov1")
args = parser.parse_args()

config = zenoh.Config()
config.insert_json5("mode", '"client"')
config.insert_json5("connect/endpoints", json.dumps([args.connect]))

with zenoh.open(config) as session:
    fixed = threading.Event()

    def on_nav(sample: zenoh.Sample) -> None:
        nav = json.loads(sample.payload.to_bytes())
        p = nav["position"]
        if not fixed.is_set():
            print(f"vehicle at north {p['x']:.2f} m, east {p['y']:.2f} m, depth {p['z']:.2f} m", flush=True)
        fixed.set()

    session.declare_subscriber(f"{args.prefix}/nav/state", on_nav)
    if not fixed.wait(timeout=30):
        raise SystemExit("no nav/state from the vehicle within 30 s")
    command = {"stamp_s": time.time(), "id": 1000, "text": args.command}
    session.put(f"{args.prefix}/mission/command", json.dumps(command), encoding=zenoh.Encoding.APPLICATION_JSON)
    print(f"sent: {args.command}", flush=True)
