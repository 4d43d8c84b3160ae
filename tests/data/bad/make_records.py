#!/usr/bin/env python3
"""Builds the edited run records of record-src/ into the binary records the corpus runs.

A source NAME.txt holds Protobuf text messages separated by lines `---`: the RecordHeader, then
one RecordFrame each. Each is encoded with protoc and written length-delimited (a varint size,
then the message), as io/record_io.cpp writes records; NAME.rec is the result. A line
`# cut N` keeps only the first N bytes (a record cut short). Rerun after changing
io/proto/record.proto or a source; `--decode FILE.rec` prints a record in the same form.
"""
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", "..", ".."))
PROTOC = ["protoc", "-I" + os.path.join(ROOT, "io", "proto"), "-I" + os.path.join(ROOT, "io")]
PROTO = os.path.join(ROOT, "io", "proto", "record.proto")


def protoc(mode, kind, data):
    return subprocess.run(PROTOC + [f"--{mode}=corca.proto.{kind}", PROTO], input=data,
                          capture_output=True, check=True).stdout


def varint(n):
    out = bytearray()
    while True:
        b = n & 0x7F
        n >>= 7
        out.append(b | (0x80 if n else 0))
        if not n:
            return bytes(out)


def build(src):
    text = open(src, encoding="utf-8").read()
    cut = None
    for line in text.splitlines():
        if line.startswith("# cut "):
            cut = int(line.split()[2])
    parts = text.split("\n---\n")
    out = b""
    for i, part in enumerate(parts):
        body = "\n".join(l for l in part.splitlines() if not l.startswith("#"))
        msg = protoc("encode", "RecordHeader" if i == 0 else "RecordFrame", body.encode())
        out += varint(len(msg)) + msg
    return out if cut is None else out[:cut]


def decode(path):
    data = open(path, "rb").read()
    at, i = 0, 0
    while at < len(data):
        n, shift = 0, 0
        while True:
            b = data[at]
            at += 1
            n |= (b & 0x7F) << shift
            shift += 7
            if not b & 0x80:
                break
        if i:
            print("---")
        print(protoc("decode", "RecordHeader" if i == 0 else "RecordFrame",
                     data[at:at + n]).decode(), end="")
        at += n
        i += 1


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "--decode":
        decode(sys.argv[2])
        sys.exit(0)
    src_dir = os.path.join(HERE, "record-src")
    for name in sorted(os.listdir(src_dir)):
        if name.endswith(".txt"):
            with open(os.path.join(HERE, name[:-4] + ".rec"), "wb") as f:
                f.write(build(os.path.join(src_dir, name)))
