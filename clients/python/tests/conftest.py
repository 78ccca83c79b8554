"""A real `synopset serve` for the tests: $SYNOPSET_BIN on the datasets in $SYNOPSET_DATASETS (colon-separated
directories), on a free port, with its own cache directory."""

import os
import re
import subprocess
import tempfile

import pytest


@pytest.fixture(scope="session")
def server():
    binary = os.environ.get("SYNOPSET_BIN")
    datasets = [d for d in os.environ.get("SYNOPSET_DATASETS", "").split(":") if d]
    if not binary or not datasets:
        pytest.skip("SYNOPSET_BIN and SYNOPSET_DATASETS name the server and its datasets (CTest sets them)")
    with tempfile.TemporaryDirectory() as cache:
        proc = subprocess.Popen([binary, "serve", *datasets, "--port", "0", "--cache-dir", cache],
                                stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        url = None
        seen = []
        for line in proc.stdout:
            seen.append(line)
            m = re.search(r"serving on (http://[^\s]+)", line)
            if m:
                url = m.group(1)
                break
        if url is None:
            proc.kill()
            pytest.fail("synopset serve did not start:\n" + "".join(seen))
        try:
            yield url
        finally:
            proc.terminate()
            proc.wait(timeout=30)
