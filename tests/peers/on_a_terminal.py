#!/usr/bin/env python3
"""Runs a command with its stdout and stderr on a pseudo-terminal (Python's own pty), as a
person at a terminal would see it, and prints what it wrote as one JSON string.

    on_a_terminal.py COMMAND [ARGS...]
"""

import json
import os
import pty
import subprocess
import sys


def main() -> int:
    master, slave = pty.openpty()
    child = subprocess.Popen(sys.argv[1:], stdin=subprocess.DEVNULL, stdout=slave, stderr=slave)
    os.close(slave)
    out = bytearray()
    while True:
        try:
            chunk = os.read(master, 65536)
        except OSError:  # EIO: the child closed the terminal
            break
        if not chunk:
            break
        out.extend(chunk)
    code = child.wait()
    print(json.dumps({"code": code, "output": out.decode("utf-8", "replace")}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
