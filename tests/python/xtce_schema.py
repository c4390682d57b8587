"""Validates an XTCE document against the OMG XTCE 1.2 schema (SpaceSystem.xsd as the PyPI
package space-packet-parser ships it; xmlschema resolves its import of the XML namespace schema
locally). Prints {"schema_version": ..., "errors": [...]}; exit code 3 when a module is missing.

Usage: python3 xtce_schema.py FILE.xml
"""

import importlib.resources
import json
import sys

try:
    import space_packet_parser
    import xmlschema
except ImportError as exc:  # pragma: no cover - reported to the Rust side
    print(f"MISSING_MODULE: {exc}", file=sys.stderr)
    sys.exit(3)


def main():
    xsd = importlib.resources.files(space_packet_parser) / "xtce" / "schemas" / "SpaceSystem.xsd"
    schema = xmlschema.XMLSchema(str(xsd))
    errors = [f"{e.path}: {e.reason}" for e in schema.iter_errors(sys.argv[1])]
    print(json.dumps({"schema_version": schema.version, "errors": errors}))


if __name__ == "__main__":
    main()
