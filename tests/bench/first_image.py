#!/usr/bin/env python3
"""Time to the first image of a cold dataset (issue 20 item 1): evicts the trajectory from the page cache
(posix_fadvise DONTNEED, no root needed), starts `synopset serve DIR` with a fresh cache directory, and
times server start -> first binary frame over the WebSocket (hello sent as soon as the port answers) and,
in a second cold run, server start -> the first REST image of frame 0 (asked again while it answers 503).
Prints one BENCH line per figure (tests/bench/README.md). Standard library only.

  tests/bench/first_image.py --synopset build/synopset --dataset DIR [--runs 2] [--port 18431]
"""
import argparse
import base64
import json
import os
import shutil
import socket
import statistics
import struct
import subprocess
import sys
import tempfile
import time
import urllib.error
import urllib.request


def evict(directory):
    for name in os.listdir(directory):
        path = os.path.join(directory, name)
        if os.path.isfile(path):
            fd = os.open(path, os.O_RDONLY)
            try:
                os.fsync(fd)
                os.posix_fadvise(fd, 0, 0, os.POSIX_FADV_DONTNEED)
            finally:
                os.close(fd)


def start(args, cache):
    evict(args.dataset)
    cmd = [args.synopset, 'serve', args.dataset, '--port', str(args.port), '--cache-dir', cache]
    t0 = time.monotonic()
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=open(os.path.join(cache, 'serve.log'), 'w'))
    while True:
        try:
            socket.create_connection(('127.0.0.1', args.port), timeout=0.2).close()
            return proc, t0
        except OSError:
            if time.monotonic() - t0 > 60:
                raise RuntimeError('the server did not listen')
            time.sleep(0.005)


def dataset_id(args):
    return json.load(urllib.request.urlopen(f'http://127.0.0.1:{args.port}/api/datasets'))['datasets'][0]['id']


def ws_first_frame(args, t0):
    ident = dataset_id(args)
    s = socket.create_connection(('127.0.0.1', args.port))
    key = base64.b64encode(os.urandom(16)).decode()
    s.sendall((f'GET /ws?dataset={ident} HTTP/1.1\r\nHost: 127.0.0.1:{args.port}\r\nUpgrade: websocket\r\n'
               f'Connection: Upgrade\r\nSec-WebSocket-Key: {key}\r\nSec-WebSocket-Version: 13\r\n\r\n').encode())
    buf = b''
    while b'\r\n\r\n' not in buf:
        buf += s.recv(4096)
    head, buf = buf.split(b'\r\n\r\n', 1)
    if b' 101 ' not in head.split(b'\r\n')[0]:
        raise RuntimeError(head.decode(errors='replace'))
    payload = json.dumps({'type': 'hello', 'width': 1280, 'height': 720, 'quality': 80}).encode()
    mask = os.urandom(4)
    assert len(payload) < 126  # the 7-bit length (a longer form for a short payload is refused)
    s.sendall(bytes([0x81, 0x80 | len(payload)]) + mask + bytes(b ^ mask[i % 4] for i, b in enumerate(payload)))
    t_hello = time.monotonic()

    def need(n):
        nonlocal buf
        while len(buf) < n:
            chunk = s.recv(1 << 16)
            if not chunk:
                raise RuntimeError('connection closed')
            buf += chunk
        out, buf = buf[:n], buf[n:]
        return out

    while True:
        b0, b1 = need(2)
        n = b1 & 0x7F
        if n == 126:
            n = struct.unpack('>H', need(2))[0]
        elif n == 127:
            n = struct.unpack('>Q', need(8))[0]
        body = need(n)
        if b0 & 0x0F == 2:  # binary: the first image
            now = time.monotonic()
            s.close()
            return now - t0, now - t_hello
        if b0 & 0x0F == 8:
            raise RuntimeError('closed: ' + body[2:].decode(errors='replace'))


def rest_first_image(args, t0):
    ident = dataset_id(args)
    url = f'http://127.0.0.1:{args.port}/api/datasets/{ident}/frames/0/image?level=5&width=1280&height=720'
    while True:
        try:
            urllib.request.urlopen(url).read()
            return time.monotonic() - t0
        except urllib.error.HTTPError as e:
            if e.code != 503:
                raise
            time.sleep(0.02)


def one(args, kind):
    cache = tempfile.mkdtemp(prefix='first-image-')
    proc, t0 = start(args, cache)
    try:
        return ws_first_frame(args, t0) if kind == 'ws' else (rest_first_image(args, t0), None)
    finally:
        proc.terminate()
        proc.wait()
        shutil.rmtree(cache, ignore_errors=True)


def main():
    p = argparse.ArgumentParser()
    p.add_argument('--synopset', default='build/synopset')
    p.add_argument('--dataset', required=True)
    p.add_argument('--runs', type=int, default=2)
    p.add_argument('--port', type=int, default=18431)
    p.add_argument('--label', default='')
    args = p.parse_args()
    size = sum(os.path.getsize(os.path.join(args.dataset, f)) for f in os.listdir(args.dataset))
    ws, hello, rest = [], [], []
    for _ in range(args.runs):  # interleaved: WebSocket, REST, WebSocket, ...
        start_to_frame, hello_to_frame = one(args, 'ws')
        ws.append(start_to_frame)
        hello.append(hello_to_frame)
        rest.append(one(args, 'rest')[0])
    load = open('/proc/loadavg').read().split()[0]
    for figure, values, what in (('first_image_ws_s', ws, 'server start -> first WebSocket frame'),
                                 ('first_image_ws_after_hello_s', hello, 'hello -> first WebSocket frame'),
                                 ('first_image_rest_s', rest, 'server start -> first REST image')):
        print('BENCH ' + json.dumps({
            'figure': figure, 'value': round(statistics.median(values), 3), 'unit': 's', 'goal': '< 1 s',
            'min': round(min(values), 3), 'max': round(max(values), 3), 'n': len(values),
            'note': f'{what}, cold ({size / 1e9:.1f} GB dataset, page cache evicted, no caches), load {load} '
                    f'{args.label}'}))
        sys.stdout.flush()


if __name__ == '__main__':
    main()
