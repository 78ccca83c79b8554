#!/usr/bin/env python3
"""Load-and-fault test (CTest label `load`): against one `synopset serve`, 50 viewers at 320x180 play
while a seek storm, an image storm and a truncate/restore loop run, for about 60 s. Passes when every
well-behaved viewer got at least one frame in every 10 s window, the server's RssAnon stayed under
400 MB, and the process never died (and exits cleanly on SIGTERM).
Usage: load_test.py BINARY DATASET_DIR [--seconds 60] [--viewers 50]"""
import argparse
import asyncio
import sys
import tempfile
import time

import scenarios as sc

WINDOW_S = 10.0
RSS_LIMIT_MB = 400.0


async def run(server, args):
    stop = asyncio.Event()
    viewers = [sc.Viewer(server, 320, 180, speed=5.0) for _ in range(args.viewers)]
    tasks = [asyncio.create_task(v.run(stop)) for v in viewers]
    await asyncio.sleep(3)  # the viewers' first frames before the faults start
    faults = [asyncio.create_task(f(server, stop)) for f in (sc.seek_storm, sc.image_storm, sc.truncate_restore)]
    start = time.monotonic()
    peak_rss, died_at = 0.0, None
    while time.monotonic() - start < args.seconds:
        rss = server.rss_mb()
        if rss is None or not server.alive():
            died_at = time.monotonic() - start
            break
        peak_rss = max(peak_rss, rss)
        await asyncio.sleep(0.5)
    end = time.monotonic()
    stop.set()
    results = await asyncio.wait_for(asyncio.gather(*tasks, *faults, return_exceptions=True), 120)
    return viewers, start, end, peak_rss, died_at, results[len(viewers):]


async def main(args):
    with tempfile.TemporaryDirectory(prefix="synopset-load-") as tmp:
        server = sc.Server(args.binary, args.dataset, tmp)
        failures = []
        try:
            if not server.wait_ready():
                failures.append("the dataset never became ready")
            else:
                viewers, start, end, peak_rss, died_at, fault_results = await run(server, args)
                sc.log(f"load: faults: seeks sent, images requested, truncate cycles = {fault_results!r}")
                if died_at is not None:
                    failures.append(f"the server died after {died_at:.1f} s")
                gaps = [v.worst_gap(start, end) for v in viewers]
                starved = [i for i, g in enumerate(gaps) if g >= WINDOW_S]
                frames = sorted(len(v.frames) for v in viewers)
                sc.log(f"load: {len(viewers)} viewers, frames each min/median/max {frames[0]}/"
                       f"{frames[len(frames) // 2]}/{frames[-1]}, worst gap {max(gaps):.1f} s, "
                       f"peak RssAnon {peak_rss:.0f} MB")
                if starved:
                    closed = [viewers[i].closed for i in starved if viewers[i].closed]
                    failures.append(f"{len(starved)} viewers went {WINDOW_S:.0f} s or more without a frame"
                                    + (f" (closed: {closed[0]})" if closed else ""))
                if peak_rss >= RSS_LIMIT_MB:
                    failures.append(f"RssAnon reached {peak_rss:.0f} MB (limit {RSS_LIMIT_MB:.0f})")
        finally:
            alive = server.alive()
            rc = server.stop()
            if alive and rc != 0:
                failures.append(f"exit status {rc} on SIGTERM")
            if not alive and not any("died" in f for f in failures):
                failures.append(f"the server died (exit status {rc})")
            if failures:
                sc.log("load: server log (end):\n" + server.log_tail(40))
        sc.log("load: " + ("FAILED: " + "; ".join(failures) if failures else "passed"))
        return 1 if failures else 0


if __name__ == "__main__":
    p = argparse.ArgumentParser()
    p.add_argument("binary")
    p.add_argument("dataset")
    p.add_argument("--seconds", type=float, default=60)
    p.add_argument("--viewers", type=int, default=50)
    sys.exit(asyncio.run(main(p.parse_args())))
