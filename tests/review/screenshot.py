"""Reading the PNG screenshots headless Chromium takes, without a library: its pixels, so
that a test can ask what the first screenful of a page shows."""
import struct
import zlib


def pixels(png_path):
    """(width, height, rows): each row a bytes object of RGB or RGBA pixels, unfiltered."""
    with open(png_path, "rb") as f:
        data = f.read()
    position, chunks = 8, b""
    width = height = 0
    channels = 4
    while position < len(data):
        length, kind = struct.unpack(">I4s", data[position:position + 8])
        body = data[position + 8:position + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            if depth != 8 or colour not in (2, 6):
                raise ValueError(f"{png_path}: only 8-bit RGB and RGBA are read here")
            channels = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            chunks += body
        position += 12 + length
    raw = zlib.decompress(chunks)
    stride = width * channels
    rows, previous = [], bytearray(stride)
    for y in range(height):
        kind = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):  # PNG's five filters, undone
            left = line[i - channels] if i >= channels else 0
            up = previous[i]
            corner = previous[i - channels] if i >= channels else 0
            if kind == 1:
                line[i] = (line[i] + left) & 0xFF
            elif kind == 2:
                line[i] = (line[i] + up) & 0xFF
            elif kind == 3:
                line[i] = (line[i] + (left + up) // 2) & 0xFF
            elif kind == 4:
                estimate = left + up - corner
                pa, pb, pc = abs(estimate - left), abs(estimate - up), abs(estimate - corner)
                line[i] = (line[i] + (left if pa <= pb and pa <= pc else up if pb <= pc else corner)) & 0xFF
        rows.append(bytes(line))
        previous = line
    return width, height, channels, rows


def count_colour(png_path, rgb, tolerance=6):
    """How many pixels are within tolerance of the colour (anti-aliasing aside)."""
    width, height, channels, rows = pixels(png_path)
    count = 0
    for row in rows:
        for x in range(0, width * channels, channels):
            if all(abs(row[x + c] - rgb[c]) <= tolerance for c in range(3)):
                count += 1
    return count


def colours(png_path, step=7):
    """The distinct colours of a sample of pixels (every step-th in each direction)."""
    width, height, channels, rows = pixels(png_path)
    return {rows[y][x * channels:x * channels + 3] for y in range(0, height, step) for x in range(0, width, step)}
