"""A minimal asyncio WebSocket and HTTP client (Python standard library only) for the hostile-client
smoke test (scripts/sanitize.sh) and the load-and-fault test (load_test.py). Loopback only."""
import asyncio
import base64
import json
import os
import struct
import urllib.request

FRAME_MAGIC = b"SYNF"


class WsClosed(Exception):
    """The server closed the connection (or it broke)."""


class WsClient:
    """One WebSocket connection: send() text or binary, recv() whole messages (text as str, binary as
    bytes). Client frames are masked as RFC 6455 requires; fragmented messages are reassembled."""

    def __init__(self, reader, writer):
        self.reader, self.writer = reader, writer

    @classmethod
    async def connect(cls, port, target, timeout=30.0):
        reader, writer = await asyncio.wait_for(asyncio.open_connection("127.0.0.1", port), timeout)
        key = base64.b64encode(os.urandom(16)).decode()
        writer.write((f"GET {target} HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nUpgrade: websocket\r\n"
                      f"Connection: Upgrade\r\nSec-WebSocket-Key: {key}\r\nSec-WebSocket-Version: 13\r\n\r\n").encode())
        head = await asyncio.wait_for(reader.readuntil(b"\r\n\r\n"), timeout)
        if b" 101 " not in head.split(b"\r\n", 1)[0]:
            writer.close()
            raise WsClosed(head.split(b"\r\n", 1)[0].decode(errors="replace"))
        return cls(reader, writer)

    def send_frame(self, opcode, payload, fin=True):
        if self.writer.transport.is_closing():
            raise WsClosed("the connection is closed")
        mask = os.urandom(4)
        n = len(payload)
        head = bytes([(0x80 if fin else 0) | opcode])
        if n < 126:
            head += bytes([0x80 | n])
        elif n < 65536:
            head += bytes([0x80 | 126]) + struct.pack(">H", n)
        else:
            head += bytes([0x80 | 127]) + struct.pack(">Q", n)
        masked = bytes(b ^ mask[i % 4] for i, b in enumerate(payload)) if n < 4096 else _mask_fast(payload, mask)
        self.writer.write(head + mask + masked)

    def send(self, message):
        if isinstance(message, (dict, list)):
            message = json.dumps(message)
        if isinstance(message, str):
            self.send_frame(0x1, message.encode())
        else:
            self.send_frame(0x2, bytes(message))

    async def drain(self):
        await self.writer.drain()

    async def recv(self):
        """The next text or binary message; answers pings; raises WsClosed on close or EOF."""
        parts, kind = [], None
        while True:
            try:
                b0, b1 = await self.reader.readexactly(2)
                n = b1 & 0x7F
                if n == 126:
                    n = struct.unpack(">H", await self.reader.readexactly(2))[0]
                elif n == 127:
                    n = struct.unpack(">Q", await self.reader.readexactly(8))[0]
                payload = await self.reader.readexactly(n)
            except (asyncio.IncompleteReadError, ConnectionError) as e:
                raise WsClosed(str(e)) from e
            opcode = b0 & 0x0F
            if opcode == 0x8:
                raise WsClosed(payload[2:].decode(errors="replace"))
            if opcode == 0x9:
                self.send_frame(0xA, payload)
                continue
            if opcode == 0xA:
                continue
            if opcode in (0x1, 0x2):
                kind = opcode
            parts.append(payload)
            if b0 & 0x80:
                data = b"".join(parts)
                return data.decode() if kind == 0x1 else data

    def close(self):
        try:
            self.send_frame(0x8, struct.pack(">H", 1000))
        except (WsClosed, OSError):
            pass
        self.writer.close()


def _mask_fast(payload, mask):
    n = len(payload)
    key = (mask * (n // 4 + 1))[:n]
    return (int.from_bytes(payload, "little") ^ int.from_bytes(key, "little")).to_bytes(n, "little")


def frame_header(data):
    """(sequence, frame, width, height) of a binary image message, or None without a valid header."""
    if len(data) < 40 or data[:4] != FRAME_MAGIC:
        return None
    sequence, frame = struct.unpack_from("<II", data, 8)
    width, height = struct.unpack_from("<HH", data, 28)
    return sequence, frame, width, height


def http_get(port, target, timeout=30.0):
    """(status, body) of GET http://127.0.0.1:port/target; status 0 when the server did not answer."""
    try:
        with urllib.request.urlopen(f"http://127.0.0.1:{port}{target}", timeout=timeout) as r:
            return r.status, r.read()
    except urllib.error.HTTPError as e:
        return e.code, e.read()
    except (OSError, ValueError):
        return 0, b""


def rss_anon_mb(pid):
    """RssAnon of a process in MB (Linux /proc), or None when it is gone."""
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith("RssAnon:"):
                    return int(line.split()[1]) / 1024.0
    except OSError:
        return None
    return None
