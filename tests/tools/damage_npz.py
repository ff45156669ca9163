#!/usr/bin/env python3
"""Writes a damaged copy of a csi artifact: damage_npz.py IN OUT EDIT...

Each EDIT is `field=VALUES` (the member field.npy replaced by VALUES, a Python literal list,
in the field's own dtype and shape when the count fits, else 1-D), `field[I]=VALUE` (the
I-th value in C order set, `nan` and `inf` allowed) or `meta.KEY=JSON` (a meta.json key
replaced by a JSON value). The tests build hostile files from good ones with it.
"""
import ast
import io
import json
import sys
import zipfile

import numpy as np


def main(source, target, edits):
    with zipfile.ZipFile(source) as archive:
        members = {name: archive.read(name) for name in archive.namelist()}
    for edit in edits:
        key, value = edit.split("=", 1)
        if key.startswith("meta."):
            meta = json.loads(members["meta.json"])
            meta[key[len("meta."):]] = json.loads(value)
            members["meta.json"] = json.dumps(meta).encode()
            continue
        if key.endswith("]"):
            key, index = key[:-1].split("[")
            values = np.load(io.BytesIO(members[key + ".npy"]))
            values.flat[int(index)] = float(value)
        else:
            old = np.load(io.BytesIO(members[key + ".npy"]))
            values = np.array(ast.literal_eval(value), dtype=old.dtype)
            if values.size == old.size:
                values = values.reshape(old.shape)
        buffer = io.BytesIO()
        np.save(buffer, values)
        members[key + ".npy"] = buffer.getvalue()
    with zipfile.ZipFile(target, "w") as archive:
        for name, data in members.items():
            archive.writestr(name, data)


if __name__ == "__main__":
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2], sys.argv[3:])
