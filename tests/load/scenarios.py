"""Clients for the hostile-client smoke test and the load-and-fault test: a served `synopset serve`,
well-behaved viewers, and the faults (seek storm from a slow reader, malformed messages, image storm,
truncate/restore of the served trajectory). Python standard library only."""
import asyncio
import json
import os
import random
import re
import shutil
import subprocess
import sys
import time
import urllib.parse

from wsclient import WsClient, WsClosed, frame_header, http_get, rss_anon_mb


class Server:
    """`synopset serve DIR --port 0` on a private copy of a dataset directory (so faults may edit it)."""

    def __init__(self, binary, dataset, tmp, extra_env=None, extra_args=()):
        self.dir = os.path.join(tmp, "dataset")
        shutil.copytree(dataset, self.dir)
        self.log_path = os.path.join(tmp, "server.log")
        env = dict(os.environ, **(extra_env or {}))
        self.log = open(self.log_path, "w")
        # stdout and stderr both go to the log (a pipe nobody drains would stall the server).
        self.proc = subprocess.Popen([binary, "serve", self.dir, "--host", "127.0.0.1", "--port", "0",
                                      "--cache-dir", os.path.join(tmp, "cache"), *extra_args],
                                     stdout=self.log, stderr=subprocess.STDOUT, env=env)
        m, end = None, time.time() + 60
        while not m and time.time() < end and self.alive():
            time.sleep(0.1)
            with open(self.log_path, errors="replace") as f:
                m = re.search(r"serving dataset '([^']+)' at http://[^:]+:(\d+)/", f.read())
        if not m:
            self.stop()
            with open(self.log_path, errors="replace") as f:
                raise RuntimeError(f"the server did not start; its log: {f.read()[-4000:]}")
        self.dataset, self.port = m.group(1), int(m.group(2))
        self.ws_target = "/ws?dataset=" + urllib.parse.quote(self.dataset)
        self.trajectory = os.path.join(self.dir, "trajectory.dat")

    def alive(self):
        return self.proc.poll() is None

    def healthy(self):
        return self.alive() and http_get(self.port, "/api/health", timeout=10)[0] == 200

    def rss_mb(self):
        return rss_anon_mb(self.proc.pid)

    def wait_ready(self, timeout=120):
        """Until /api/datasets says the dataset is ready (indexed); False on timeout or death."""
        end = time.time() + timeout
        while time.time() < end and self.alive():
            status, body = http_get(self.port, "/api/datasets", timeout=10)
            if status == 200 and _ready(json.loads(body), self.dataset):
                return True
            time.sleep(0.2)
        return False

    def log_tail(self, n=40):
        if not self.log.closed:
            self.log.flush()
        with open(self.log_path, errors="replace") as f:
            return "".join(f.readlines()[-n:])

    def stop(self):
        if self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        self.log.close()
        return self.proc.returncode


def _ready(doc, dataset):
    """True when a JSON document holds an object with this id and "ready": true."""
    if isinstance(doc, dict):
        if doc.get("id") == dataset and doc.get("ready") is True:
            return True
        return any(_ready(v, dataset) for v in doc.values())
    if isinstance(doc, list):
        return any(_ready(v, dataset) for v in doc)
    return False


class Viewer:
    """A well-behaved viewer: hello at width x height, plays at `speed` frames/s, reads everything
    promptly and acknowledges every image (`ack`), seeks to 0 and plays again at the end. `frames` holds the arrival time of every image."""

    def __init__(self, server, width=320, height=180, speed=10.0):
        self.server, self.width, self.height, self.speed = server, width, height, speed
        self.frames, self.closed, self.error = [], None, None

    async def run(self, stop):
        try:
            ws = await WsClient.connect(self.server.port, self.server.ws_target)
        except (OSError, WsClosed, asyncio.TimeoutError) as e:
            self.closed = f"connect: {e}"
            return
        ws.send({"type": "hello", "width": self.width, "height": self.height, "quality": 70})
        ws.send({"type": "speed", "frames_per_second": self.speed})
        ws.send({"type": "play"})
        try:
            while not stop.is_set():
                try:
                    msg = await asyncio.wait_for(ws.recv(), 0.5)
                except asyncio.TimeoutError:
                    continue
                if isinstance(msg, bytes):
                    header = frame_header(msg)
                    if header:
                        self.frames.append(time.monotonic())
                        ws.send({"type": "ack", "seq": header[0]})  # as the web client does
                    continue
                m = json.loads(msg)
                at_end = m.get("frames", 0) > 0 and m.get("frame") == m.get("frames") - 1
                if m.get("type") == "state" and not m.get("playing") and at_end:
                    ws.send({"type": "seek", "frame": 0})
                    ws.send({"type": "play"})
                elif m.get("type") == "error":
                    self.error = m
        except WsClosed as e:
            self.closed = f"closed by the server: {e}"
        finally:
            ws.close()

    def worst_gap(self, start, end, window=10.0):
        """Whether every [t, t + window) within [start, end) held a frame: the largest gap between
        consecutive frames (counting start and end), in seconds."""
        times = [start] + [t for t in self.frames if start <= t < end] + [end]
        return max(b - a for a, b in zip(times, times[1:]))


async def seek_storm(server, stop, seeks_per_burst=2000, read_every_s=1.0):
    """A client that sends thousands of seeks per second and reads one message a second (a browser
    scrubbing over a slow tunnel). Reconnects when the server closes it (which it may, as too slow)."""
    sent = 0
    while not stop.is_set():
        try:
            ws = await WsClient.connect(server.port, server.ws_target)
            ws.send({"type": "hello", "width": 320, "height": 180, "quality": 50})
            last_read = time.monotonic()
            while not stop.is_set():
                for _ in range(seeks_per_burst // 20):
                    ws.send({"type": "seek", "frame": random.randrange(0, 60)})
                    sent += 1
                await ws.drain()
                if time.monotonic() - last_read >= read_every_s:
                    await asyncio.wait_for(ws.recv(), 5)
                    last_read = time.monotonic()
                await asyncio.sleep(0.01)
        except (OSError, WsClosed, asyncio.TimeoutError):
            await asyncio.sleep(0.2)
    return sent


MALFORMED = [
    "{not json", "[1,2]", "null", '"hello"', "{}", '{"type":"teleport"}', '{"type":"seek"}',
    '{"type":"seek","frame":-1}', '{"type":"seek","frame":1e300}', '{"type":"seek","frame":"x"}',
    '{"type":"hello","width":0,"height":0}', '{"type":"hello","width":100000,"height":100000}',
    '{"type":"resize","width":-5,"height":7}', '{"type":"speed","frames_per_second":-1e308}',
    '{"type":"level","level":1e999}', '{"type":"level","level":"NaN"}', '{"type":"screenshot","format":"gif"}',
    '{"type":"strand_order","order":[1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1]}',
    '{"type":"give_control","to":"nobody"}', '{"type":"camera","azimuth":1e308,"elevation":-1e308}',
    '{"type":"ack","sequence":-1}', "\x00\x01\x02", '{"type":"seek","frame":3' + " " * 100000 + "}",
    "[" * 100000, '{"a":' * 10000 + "1" + "}" * 10000,
]


async def malformed_messages(server, stop):
    """Malformed text, binary and oversized messages from several connections, then invalid UTF-8 and
    a close in the middle of a message. The server may close each connection; it must not die."""
    rounds = 0
    while not stop.is_set():
        try:
            ws = await WsClient.connect(server.port, server.ws_target)
            ws.send({"type": "hello", "width": 320, "height": 180, "quality": 50})
            for m in MALFORMED:
                ws.send(m)
            ws.send(bytes(range(256)) * 4)       # binary from a client
            ws.send_frame(0x1, b"\xff\xfe\xfd")  # invalid UTF-8 text
            ws.send_frame(0x1, b'{"type":"se', fin=False)  # a fragment, then the connection drops
            await ws.drain()
            await asyncio.sleep(0.1)
            ws.writer.close()
        except (OSError, WsClosed, asyncio.TimeoutError):
            pass
        rounds += 1
        await asyncio.sleep(0.2)
    return rounds


async def image_storm(server, stop, parallel=12, size=(1024, 768)):
    """Parallel REST images (both formats, all levels) plus WebSocket screenshots, without pause."""
    loop = asyncio.get_running_loop()
    count = [0]

    def one():
        level = random.choice([1, 2, 3, 4, 4.5, 5, 6, 7])
        fmt = random.choice(["jpeg", "png"])
        frame = random.randrange(0, 30)
        status, _ = http_get(server.port, f"/api/datasets/{server.dataset}/frames/{frame}/image?width={size[0]}"
                                          f"&height={size[1]}&level={level}&format={fmt}", timeout=60)
        count[0] += 1
        return status

    async def worker():
        while not stop.is_set():
            await loop.run_in_executor(None, one)

    async def screenshots():
        while not stop.is_set():
            try:
                ws = await WsClient.connect(server.port, server.ws_target)
                ws.send({"type": "hello", "width": 320, "height": 180, "quality": 50})
                for _ in range(20):
                    ws.send({"type": "screenshot", "format": "png", "width": 1920, "height": 1080})
                end = time.monotonic() + 5
                while time.monotonic() < end and not stop.is_set():
                    await asyncio.wait_for(ws.recv(), 5)
                ws.close()
            except (OSError, WsClosed, asyncio.TimeoutError):
                await asyncio.sleep(0.2)

    await asyncio.gather(*[worker() for _ in range(parallel)], screenshots())
    return count[0]


async def truncate_restore(server, stop, period_s=2.0):
    """Truncates the served trajectory to a third, then restores it (as an oxDNA restart does with
    O_TRUNC and a rewrite), over and over."""
    with open(server.trajectory, "rb") as f:
        original = f.read()
    cycles = 0
    while not stop.is_set():
        with open(server.trajectory, "r+b") as f:
            f.truncate(len(original) // 3)
        await asyncio.sleep(period_s)
        with open(server.trajectory, "wb") as f:
            f.write(original)
        await asyncio.sleep(period_s)
        cycles += 1
    with open(server.trajectory, "wb") as f:
        f.write(original)
    return cycles


def log(*args):
    print(*args, flush=True, file=sys.stdout)
