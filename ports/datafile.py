"""Writes the data files of docs/data/ that the ports' scripts measure.

Imported by ports/embedded-json.py and ports/cortex-m-example/firmware-json.py.
"""

import json
import os


def write_json(path, data):
    """Writes `data` to `path` as indented JSON, atomically: into a
    temporary file beside it, then renamed over `path`, so a reader never
    sees half a file and a failed run leaves the old one."""
    tmp = f"{path}.tmp-{os.getpid()}"
    with open(tmp, "w", encoding="utf-8") as f:
        json.dump(data, f, indent=1)
        f.write("\n")
    os.replace(tmp, path)
