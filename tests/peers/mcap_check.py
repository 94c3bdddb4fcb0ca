#!/usr/bin/env python3
"""Reads an AquaChat recording with the MCAP project's own Python reader, decodes every
message as JSON and checks it against its channel's JSON schema.

    mcap_check.py FILE [--truncated]

Prints one JSON object: {"channels": {topic: {"schema": name, "messages": n,
"first_s": t, "last_s": t}}, "metadata": {...}, "truncated": bool}. Exits 1 on a message that
does not decode or does not match its schema. --truncated reads a file whose writer was
killed (no summary, maybe a partial record at the end) with the streaming reader, as far as
it goes."""

import json
import sys

import jsonschema
from mcap.exceptions import McapError
from mcap.reader import NonSeekingReader, make_reader


def main() -> int:
    path = sys.argv[1]
    truncated = "--truncated" in sys.argv[2:]
    validators = {}
    channels = {}
    metadata = {}
    cut = False
    with open(path, "rb") as f:
        reader = NonSeekingReader(f) if truncated else make_reader(f)
        if not truncated:
            metadata = {m.name: dict(m.metadata) for m in reader.iter_metadata()}
        try:
            for schema, channel, message in reader.iter_messages(log_time_order=not truncated):
                if schema is None or schema.encoding != "jsonschema" or channel.message_encoding != "json":
                    print(f"{channel.topic}: not JSON with a JSON schema", file=sys.stderr)
                    return 1
                validator = validators.get(schema.id)
                if validator is None:
                    doc = json.loads(schema.data)
                    jsonschema.validators.validator_for(doc).check_schema(doc)
                    validator = jsonschema.validators.validator_for(doc)(doc)
                    validators[schema.id] = validator
                value = json.loads(message.data)
                errors = sorted(validator.iter_errors(value), key=str)
                if errors:
                    print(f"{channel.topic}: {errors[0].message}", file=sys.stderr)
                    return 1
                c = channels.setdefault(
                    channel.topic,
                    {"schema": schema.name, "messages": 0, "first_s": None, "last_s": None},
                )
                c["messages"] += 1
                t = message.log_time / 1e9
                c["first_s"] = t if c["first_s"] is None else min(c["first_s"], t)
                c["last_s"] = t if c["last_s"] is None else max(c["last_s"], t)
        except (McapError, EOFError, ValueError) as e:
            if not truncated:
                raise
            cut = True
            print(f"stopped at the cut: {e!r}", file=sys.stderr)
    print(json.dumps({"channels": channels, "metadata": metadata, "truncated": cut}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
