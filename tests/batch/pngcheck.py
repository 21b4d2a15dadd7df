"""A small PNG decoder (Python's zlib only) for the batch tests: it shares no code with the
writer under test (OpenImageIO, libpng). Decodes 8-bit greyscale, RGB and RGBA, non-interlaced,
with every row filter; checks the signature, each chunk's CRC and that IEND ends the file."""
import struct
import zlib

SIGNATURE = b'\x89PNG\r\n\x1a\n'


class PngError(Exception):
    pass


def decode(path):
    """Returns (width, height, rgba bytes, row-major from the top)."""
    with open(path, 'rb') as f:
        data = f.read()
    if not data.startswith(SIGNATURE):
        raise PngError(f'{path}: not a PNG (signature)')
    pos, header, idat, ended = 8, None, [], False
    while pos < len(data):
        if pos + 8 > len(data):
            raise PngError(f'{path}: truncated chunk header at byte {pos}')
        length, kind = struct.unpack('>I4s', data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        crc_at = pos + 8 + length
        if crc_at + 4 > len(data):
            raise PngError(f'{path}: truncated {kind!r} chunk')
        (crc,) = struct.unpack('>I', data[crc_at:crc_at + 4])
        if zlib.crc32(kind + body) & 0xffffffff != crc:
            raise PngError(f'{path}: bad CRC in {kind!r}')
        pos = crc_at + 4
        if kind == b'IHDR':
            header = struct.unpack('>IIBBBBB', body)
        elif kind == b'IDAT':
            idat.append(body)
        elif kind == b'IEND':
            ended = True
            break
    if not ended or pos != len(data):
        raise PngError(f'{path}: no IEND at the end')
    if header is None:
        raise PngError(f'{path}: no IHDR')
    width, height, depth, colour, _, _, interlace = header
    channels = {0: 1, 2: 3, 6: 4}.get(colour)
    if depth != 8 or channels is None or interlace != 0:
        raise PngError(f'{path}: unsupported PNG (depth {depth}, colour {colour}, interlace {interlace})')
    raw = zlib.decompress(b''.join(idat))
    stride = width * channels
    if len(raw) != height * (stride + 1):
        raise PngError(f'{path}: {len(raw)} bytes of image data, expected {height * (stride + 1)}')
    out = bytearray(height * stride)
    prev = bytearray(stride)
    for y in range(height):
        kind = raw[y * (stride + 1)]
        row = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = row[i - channels] if i >= channels else 0
            b = prev[i]
            c = prev[i - channels] if i >= channels else 0
            if kind == 0:
                break
            elif kind == 1:
                row[i] = (row[i] + a) & 255
            elif kind == 2:
                row[i] = (row[i] + b) & 255
            elif kind == 3:
                row[i] = (row[i] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                row[i] = (row[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
            else:
                raise PngError(f'{path}: bad filter {kind} in row {y}')
        out[y * stride:(y + 1) * stride] = row
        prev = row
    if channels == 4:
        return width, height, bytes(out)
    rgba = bytearray(width * height * 4)
    for i in range(width * height):
        px = out[i * channels:(i + 1) * channels]
        rgba[i * 4:i * 4 + 4] = bytes(px * 3 if channels == 1 else px) + b'\xff'
    return width, height, bytes(rgba)
