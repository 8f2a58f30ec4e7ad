#!/usr/bin/python3
"""errand: the mixture weights sphinxtrain's bw needs, from the acoustic model's sendump.

Debian's pocketsphinx-en-us ships its mixture weights only as `sendump`: 8-bit values of
-log base 1.0001, shifted right by mixw_shift, one byte per senone, laid out per feature stream
and codeword. bw reads a Sphinx-III `mixture_weights` file (senone x stream x codeword, 32-bit
floats). This is a Python 3 port of what sphinxtrain's own sendump.py (Python 2, which Debian
no longer has) reads, plus the writer; no third-party modules.

    sendump_to_mixw.py MODEL/sendump OUT/mixture_weights
"""
import array
import struct
import sys


def fail(message):
    sys.exit(f"sendump_to_mixw: {message}")


def read_sendump(path):
    with open(path, "rb") as f:
        data = f.read()
    at = 0
    order = "<"

    def number():
        nonlocal at, order
        if at + 4 > len(data):
            fail(f"{path}: ends inside its header")
        (value,) = struct.unpack_from(order + "I", data, at)
        if value > 65536 and order == "<":  # written big-endian
            order = ">"
            (value,) = struct.unpack_from(order + "I", data, at)
        at += 4
        return value

    def text():
        nonlocal at
        length = number()
        if length == 0:
            return None
        value = data[at:at + length - 1].decode("latin-1")
        at += length
        return value

    fields = {"mixw_shift": 10, "cluster_count": 0, "feature_count": 0}
    text()  # title
    while (line := text()) is not None:
        parts = line.split()
        if len(parts) == 2 and parts[0] in ("mixture_count", "model_count", "mixw_shift", "cluster_count", "feature_count"):
            fields[parts[0]] = int(parts[1])
    if fields["cluster_count"] != 0:
        fail(f"{path}: clustered (4-bit) mixture weights are not supported")
    codewords = number()
    senones = number()
    streams = fields["feature_count"]
    if streams == 0 or codewords == 0 or senones == 0:
        fail(f"{path}: no streams, codewords or senones in its header")
    if at + streams * codewords * senones > len(data):
        fail(f"{path}: holds fewer weights than its header says ({streams} x {codewords} x {senones})")
    return data, at, streams, codewords, senones, fields["mixw_shift"]


def write_mixw(path, data, at, streams, codewords, senones, shift):
    # weights[senone][stream][codeword], each (senone, stream) normalised to sum to 1.
    probability = [1.0001 ** -(q << shift) for q in range(256)]
    weights = array.array("f", bytes(4 * senones * streams * codewords))
    for stream in range(streams):
        for codeword in range(codewords):
            row = data[at:at + senones]
            at += senones
            for senone, q in enumerate(row):
                weights[(senone * streams + stream) * codewords + codeword] = probability[q]
    for start in range(0, len(weights), codewords):
        total = sum(weights[start:start + codewords])
        for i in range(start, start + codewords):
            weights[i] /= total
    if sys.byteorder != "little":
        weights.byteswap()
    header = b"s3\nversion 1.0\n"
    pad = (len(header) + len(b"endhdr\n")) & 3
    header += (b" " * (4 - pad) if pad else b"") + b"endhdr\n"
    with open(path, "wb") as out:
        out.write(header)
        out.write(struct.pack("<i", 0x11223344))
        out.write(struct.pack("<IIII", senones, streams, codewords, senones * streams * codewords))
        out.write(weights.tobytes())


if __name__ == "__main__":
    if len(sys.argv) != 3:
        fail("usage: sendump_to_mixw.py MODEL/sendump OUT/mixture_weights")
    write_mixw(sys.argv[2], *read_sendump(sys.argv[1]))
