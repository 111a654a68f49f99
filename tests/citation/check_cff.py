#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""CITATION.cff is valid CFF 1.2.0 and carries the version of CMakeLists.txt's project(VERSION).

usage: /usr/bin/python3 check_cff.py CITATION.cff SCHEMA.json VERSION

Validates the file (Debian's python3-yaml and python3-jsonschema, draft 7 with format checks)
against SCHEMA (tests/citation/cff-1.2.0-rules.json: the CFF 1.2.0 rules; no Debian package
ships the official schema), whose SPDX identifiers are filled in from Debian's
node-spdx-license-ids (SPDX_IDS below). To show that the schema can fail, broken copies of the
file (a required key removed, a reference of an unknown type, a bad date, an unknown key, a
license that is no SPDX identifier, a DOI given as a resolver URL) must each be refused. Exit 0
when all holds, 1 with one line per problem otherwise.
"""
import copy
import datetime
import json
import sys

import jsonschema
import yaml

# The SPDX license list as Debian ships it (package node-spdx-license-ids): JSON lists of the
# current ids and of the deprecated ones (GPL-3.0, GPL-3.0+, ...), which CFF 1.2.0 also accepts.
SPDX_IDS = ("/usr/share/nodejs/spdx-license-ids/index.json", "/usr/share/nodejs/spdx-license-ids/deprecated.json")


def as_json(node):
    """YAML reads 2026-12-20 as a date; the schema, like JSON, wants the text."""
    if isinstance(node, dict):
        return {k: as_json(v) for k, v in node.items()}
    if isinstance(node, list):
        return [as_json(v) for v in node]
    if isinstance(node, (datetime.date, datetime.datetime)):
        return node.isoformat()
    return node


def main():
    if len(sys.argv) != 4:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    path, schema_path, version = sys.argv[1:]
    with open(path, encoding="utf-8") as f:
        cff = as_json(yaml.safe_load(f))
    with open(schema_path, encoding="utf-8") as f:
        schema = json.load(f)
    spdx = []
    for ids in SPDX_IDS:
        try:
            with open(ids, encoding="utf-8") as f:
                listed = json.load(f)
        except OSError as e:
            print(f"{ids}: cannot read the SPDX license list ({e.strerror}); install node-spdx-license-ids",
                  file=sys.stderr)
            return 1
        except ValueError as e:
            print(f"{ids}: not JSON ({e})", file=sys.stderr)
            return 1
        if not isinstance(listed, list) or not all(isinstance(i, str) for i in listed):
            print(f"{ids}: not a JSON list of license identifiers", file=sys.stderr)
            return 1
        spdx += listed
    definition = schema.get("definitions", {}).get("spdx")
    if not isinstance(definition, dict):
        print(f"{schema_path}: no definitions/spdx to fill with the SPDX license list", file=sys.stderr)
        return 1
    definition["enum"] = spdx
    validator = jsonschema.Draft7Validator(schema, format_checker=jsonschema.FormatChecker())

    problems = [f"{path}: {'/'.join(map(str, e.absolute_path)) or '(top)'}: {e.message}"
                for e in validator.iter_errors(cff)]
    if str(cff.get("version")) != version:
        problems.append(f"{path}: version {cff.get('version')!r}, but CMakeLists.txt's project(VERSION) is {version}")

    broken = []
    for key in ("authors", "cff-version", "message", "title"):
        b = copy.deepcopy(cff)
        b.pop(key, None)
        broken.append((f"without {key}", b))
    b = copy.deepcopy(cff)
    b.setdefault("references", [{"authors": [{"name": "x"}], "title": "x"}])[0]["type"] = "paper"
    broken.append(("a reference of type 'paper'", b))
    # Top-level keys set to a value the format refuses.
    for what, key, value in (("date-released 2026-13-01", "date-released", "2026-13-01"),
                             ("an unknown key repository_code", "repository_code", "https://example.org"),
                             ("license GPL3 (no SPDX identifier)", "license", "GPL3"),
                             ("a DOI given as a resolver URL", "doi", "https://doi.org/10.1016/0045-7825(96)01012-2")):
        b = copy.deepcopy(cff)
        b[key] = value
        broken.append((what, b))
    for what, b in broken:
        if validator.is_valid(b):
            problems.append(f"{schema_path}: accepts a CITATION.cff {what}")

    for p in problems:
        print(p)
    if problems:
        return 1
    print(f"{path}: valid CFF 1.2.0 (version {version}); {len(broken)} broken copies refused")
    return 0


if __name__ == "__main__":
    sys.exit(main())
