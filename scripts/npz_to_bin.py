#!/usr/bin/env python3
"""Converts a navground reference .npz (reference/navground/*/poses/run_<seed>.npz) into a
flat little-endian file the Rust tests can read without numpy:

    magic b"NPZBIN1\\0", u32 number of arrays, then per array:
    u32 name length, name (utf-8), u8 dtype (0 = f32, 1 = f64, 2 = i16, 3 = u32, 4 = u8),
    u32 ndim, u32 dims[ndim], raw data (C order, little-endian).

Usage: npz_to_bin.py IN.npz OUT.bin
"""
import struct
import sys

import numpy as np

CODES = {np.dtype('<f4'): 0, np.dtype('<f8'): 1, np.dtype('<i2'): 2, np.dtype('<u4'): 3, np.dtype('u1'): 4,
         np.dtype('bool'): 4}


def main():
    src, dst = sys.argv[1], sys.argv[2]
    d = np.load(src)
    out = [b"NPZBIN1\0", struct.pack('<I', len(d.files))]
    for name in d.files:
        a = np.ascontiguousarray(d[name])
        if a.dtype == np.dtype('bool'):
            a = a.astype('u1')
        a = a.astype(a.dtype.newbyteorder('<'))
        code = CODES[a.dtype]
        nb = name.encode()
        out.append(struct.pack('<I', len(nb)) + nb + struct.pack('<BI', code, a.ndim))
        out.append(struct.pack('<%dI' % a.ndim, *a.shape))
        out.append(a.tobytes())
    with open(dst, 'wb') as f:
        f.write(b''.join(out))


if __name__ == '__main__':
    main()
