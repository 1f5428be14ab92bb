#!/usr/bin/env python3
"""Upgrade a sedrans checkpoint file to a new format version by inserting one
double item after a named item (src/core/checkpoint.hpp layout); the payload
length, the section length and the CRC-32 are rewritten. For corpus inputs
that are not plain checkpoints (fuzzer finds), so that they keep reaching the
decoder they were found in after a format change."""
import struct, sys, zlib

def main(path, version, after, name, value):
    b = open(path, 'rb').read()
    n = struct.unpack_from('<I', b, 24)[0]
    hdr_end = 28 + n
    P = struct.unpack_from('<Q', b, hdr_end)[0]
    pay0 = hdr_end + 12
    pay = bytearray(b[pay0:pay0 + P])
    tail = b[pay0 + P:]
    off = 0
    while off < len(pay):
        tl = pay[off]; tag = bytes(pay[off + 1:off + 1 + tl]); lo = off + 1 + tl
        body_len = struct.unpack_from('<Q', pay, lo)[0]; body0 = lo + 8; body_end = body0 + body_len
        i = body0
        while i < body_end:
            nl = pay[i]; nm = bytes(pay[i + 1:i + 1 + nl]).decode(); j = i + 1 + nl
            typ = pay[j]; es, cnt = struct.unpack_from('<IQ', pay, j + 1)
            item_end = j + 13 + es * cnt
            if nm == after:
                new = bytes([len(name)]) + name.encode() + bytes([typ]) + struct.pack('<IQ', 8, 1) + struct.pack('<d', value)
                pay[item_end:item_end] = new
                struct.pack_into('<Q', pay, lo, body_len + len(new))
                out = bytearray(b[:pay0])
                struct.pack_into('<I', out, 12, version)
                struct.pack_into('<Q', out, hdr_end, len(pay))
                struct.pack_into('<I', out, hdr_end + 8, zlib.crc32(bytes(pay)) & 0xffffffff)
                open(path, 'wb').write(bytes(out) + bytes(pay) + tail)
                print(f"{path}: {name} inserted after {after} in section {tag.decode()}, version {version}")
                return
            i = item_end
        off = body_end
    sys.exit(f"{path}: item {after} not found")

if __name__ == '__main__':
    main(sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4], float(sys.argv[5]))
