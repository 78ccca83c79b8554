#!/usr/bin/env python3
"""Hostile-client smoke test (scripts/sanitize.sh): one `synopset serve` (an ASan/UBSan build there)
under, one after the other, a seek storm from a slow reader, malformed messages, an image storm and a
truncate/restore loop of the served trajectory, with a well-behaved viewer throughout. After each phase
the server must still be alive and answer /api/health; at the end it must exit cleanly on SIGTERM
(a sanitizer report makes the exit status non-zero).
Usage: hostile_smoke.py BINARY DATASET_DIR [--seconds-per-phase S]"""
import argparse
import asyncio
import sys
import tempfile
import time

import scenarios as sc


async def phase(server, name, fault, seconds):
    stop = asyncio.Event()
    viewer = sc.Viewer(server)
    tasks = [asyncio.create_task(viewer.run(stop)), asyncio.create_task(fault(server, stop))]
    start = time.monotonic()
    while time.monotonic() - start < seconds and server.alive():
        await asyncio.sleep(0.25)
    stop.set()
    results = await asyncio.wait_for(asyncio.gather(*tasks, return_exceptions=True), 60)
    ok = server.alive() and server.healthy()
    sc.log(f"hostile: {name}: {'ok' if ok else 'SERVER DOWN'}; fault result {results[1]!r}; "
           f"viewer got {len(viewer.frames)} frames{'; ' + viewer.closed if viewer.closed else ''}")
    return ok


async def main(args):
    """Each phase against a fresh server, so that one fault's crash does not hide the others'."""
    phases = [("seek storm from a slow reader", sc.seek_storm), ("malformed messages", sc.malformed_messages),
              ("image storm", sc.image_storm), ("truncate/restore", sc.truncate_restore)]
    failed = []
    for name, fault in phases:
        with tempfile.TemporaryDirectory(prefix="synopset-hostile-") as tmp:
            server = sc.Server(args.binary, args.dataset, tmp)
            problem = None
            try:
                if not server.wait_ready():
                    problem = "the dataset never became ready"
                elif not await phase(server, name, fault, args.seconds_per_phase):
                    problem = "the server stopped answering"
            finally:
                alive = server.alive()
                rc = server.stop()
                if not alive:
                    problem = f"the server died (exit status {rc})"
                elif rc != 0:
                    problem = f"exit status {rc} on SIGTERM"
                if problem:
                    failed.append(f"{name}: {problem}")
                    sc.log(f"hostile: {name}: server log (end):\n" + server.log_tail(60))
    sc.log("hostile: " + ("FAILED: " + "; ".join(failed) if failed else "passed"))
    return 1 if failed else 0


if __name__ == "__main__":
    p = argparse.ArgumentParser()
    p.add_argument("binary")
    p.add_argument("dataset")
    p.add_argument("--seconds-per-phase", type=float, default=15)
    sys.exit(asyncio.run(main(p.parse_args())))
