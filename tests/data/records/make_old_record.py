#!/usr/bin/env python3
"""Makes old-format.rec: a run record as corca wrote it before records carried routes, corridors
and contacts (record.proto fields RecordHeader 20, 21 and RecordFrame 20), by dropping those
fields from a new record. Readers must still accept such files (tests/cli/replay_test.cpp).

usage: make_old_record.py NEW.rec OLD.rec
"""
import sys


def varint(data, i):
    value, shift = 0, 0
    while True:
        b = data[i]
        i += 1
        value |= (b & 0x7F) << shift
        shift += 7
        if b < 0x80:
            return value, i


def encode_varint(value):
    out = bytearray()
    while True:
        b = value & 0x7F
        value >>= 7
        out.append(b | (0x80 if value else 0))
        if not value:
            return bytes(out)


def strip(message, dropped):
    """The message without the fields numbered in `dropped`; wire format only, no schema."""
    out, i = bytearray(), 0
    while i < len(message):
        start = i
        key, i = varint(message, i)
        field, wire = key >> 3, key & 7
        if wire == 0:
            _, i = varint(message, i)
        elif wire == 1:
            i += 8
        elif wire == 2:
            length, i = varint(message, i)
            i += length
        elif wire == 5:
            i += 4
        else:
            raise ValueError(f"unsupported wire type {wire}")
        if field not in dropped:
            out += message[start:i]
    return bytes(out)


def main():
    data = open(sys.argv[1], "rb").read()
    out, i, first = bytearray(), 0, True
    while i < len(data):
        size, i = varint(data, i)
        message = strip(data[i:i + size], {20, 21} if first else {20})
        out += encode_varint(len(message)) + message
        i += size
        first = False
    open(sys.argv[2], "wb").write(out)


if __name__ == "__main__":
    main()
