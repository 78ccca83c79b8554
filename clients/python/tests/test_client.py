"""synopset_client against a real server on the oxDNA runs of tests/data (duplex20-melt: 40 nt, 2 strands;
duplex20-zstd-85C, the same duplex at 85 C, to compare with)."""

import csv
import io
import time
import urllib.request

import pytest

from synopset_client import Client, SynopsetError

DATASET = "duplex20-melt"
OTHER = "duplex20-zstd-85C"


@pytest.fixture(scope="session")
def client(server):
    c = Client(server)
    deadline = time.time() + 60
    # Ready and the SynopBond table complete (analysis runs in the background).
    while time.time() < deadline:
        metas = [c._json("/api/datasets/" + d) for d in (DATASET, OTHER)]
        if all(m["ready"] and m["progress"]["bonds"]["complete"] for m in metas):
            return c
        time.sleep(0.1)
    pytest.fail("the dataset did not become ready")


def test_datasets_and_strands(client):
    ids = [d["id"] for d in client.datasets()]
    assert DATASET in ids
    strands = client.strands(DATASET)
    assert [s["length"] for s in strands] == [20, 20]
    assert all(s["colour"].startswith("#") for s in strands)


def test_synopbond_rows_are_the_csv(client, server):
    with urllib.request.urlopen(f"{server}/api/datasets/{DATASET}/synopbond?format=csv&from=2&to=7") as r:
        expected = list(csv.DictReader(io.StringIO(r.read().decode())))
    table = client.synopbond(DATASET, start=2, stop=7)
    try:
        rows = table.to_dict("records")
    except AttributeError:  # no pandas: the list of dicts itself
        rows = table
    assert len(rows) == 5
    assert list(rows[0].keys()) == ["frame", "step", "s1", "s2"]
    for got, want in zip(rows, expected):
        assert {k: str(v) for k, v in got.items()} == want
    assert rows[0]["frame"] == 2


def test_synopbond_without_pandas_is_a_list_of_dicts(client, monkeypatch):
    import builtins

    real_import = builtins.__import__

    def no_pandas(name, *args, **kwargs):
        if name == "pandas":
            raise ImportError("no pandas here")
        return real_import(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", no_pandas)
    rows = client.synopbond(DATASET, stride=5)
    assert isinstance(rows, list)
    assert list(rows[0].keys()) == ["frame_from", "frame_to", "s1", "s2"]
    assert rows[0]["frame_from"] == 0 and rows[0]["frame_to"] == 5


def test_synopbond_is_a_dataframe_with_pandas(client):
    pandas = pytest.importorskip("pandas")
    table = client.synopbond(DATASET, start=0, stop=3)
    assert isinstance(table, pandas.DataFrame)
    assert list(table.columns) == ["frame", "step", "s1", "s2"]


def test_bonds_and_occupancy(client):
    b = client.bonds(DATASET, 3)
    assert b["frame"] == 3
    assert len(b["status"]) == 40
    occ = client.occupancy(DATASET, 0, 4)
    assert occ["meta"]["dataset"] == DATASET
    assert (occ["from"], occ["to"]) == (0, 4)
    assert len(occ["correct"]) == 40
    assert all(0.0 <= x <= 1.0 for x in occ["correct"])
    assert all(abs(c + i - b) < 1e-12 for c, i, b in zip(occ["correct"], occ["incorrect"], occ["bonded"]))
    assert "wrong_partner" not in occ
    assert len(client.occupancy(DATASET, 0, 4, wrong_partner=True)["wrong_partner"]) == 40


def test_image_is_png(client):
    png = client.image(DATASET, 0, level=4, width=64, height=48)
    assert png[:8] == b"\x89PNG\r\n\x1a\n"


def test_errors_carry_the_servers_code(client):
    with pytest.raises(SynopsetError) as e:
        client.bonds(DATASET, 10**6)
    assert e.value.status == 404
    assert e.value.code == "no_such_frame"
    assert "beyond the last frame" in e.value.message
    with pytest.raises(SynopsetError) as e:
        client.strands("no-such-dataset")
    assert (e.value.status, e.value.code) == (404, "not_found")


def test_structure_is_pdb_or_mmcif(client):
    text = client.structure(DATASET, 0, fmt="pdb")
    lines = text.splitlines()
    atoms = [line for line in lines if line.startswith("ATOM  ")]
    assert atoms and all(len(line) == 80 for line in lines)
    assert {line[21] for line in atoms} == {"A", "B"}  # one chain per strand
    assert {line[17:20] for line in atoms} <= {" DA", " DC", " DG", " DT"}
    assert any(line.startswith("REMARK 999 DATASET: " + DATASET) for line in lines)
    cif = client.structure(DATASET, 0, fmt="cif", strands=[2], bfactor="occupancy", start=0, stop=10)
    assert cif.startswith("data_")
    assert "_atom_site.B_iso_or_equiv" in cif
    with pytest.raises(SynopsetError) as e:
        client.structure(DATASET, 0, fmt="xyz")
    assert (e.value.status, e.value.code) == (400, "bad_query")


def test_view_url_and_iframe(client, server):
    assert client.view_url(DATASET, session="lab") == f"{server}/?dataset={DATASET}&session=lab"
    ipython = pytest.importorskip("IPython.display")
    frame = client.view(DATASET)
    assert isinstance(frame, ipython.IFrame)
    assert frame.src == f"{server}/?dataset={DATASET}"


def test_compare_json_and_table_agree(client):
    c = client.compare([DATASET, OTHER], clock="fraction", buckets=4)
    assert c["datasets"] == [DATASET, OTHER]
    assert c["clock"] == "fraction"
    assert len(c["buckets"]) == 4
    assert set(c["milestones"]) == {DATASET, OTHER}
    assert set(c["milestones"][DATASET]) == {"25", "50", "75"}
    rows = client.compare_table([DATASET, OTHER], clock="fraction", buckets=4)
    try:
        rows = rows.to_dict("records")
    except AttributeError:  # no pandas: the list of dicts itself
        pass
    assert len(rows) == 4 * 2 * 2  # buckets x runs x strands
    for row in rows:
        k, r, s = row["bucket"], [DATASET, OTHER].index(row["dataset"]), row["strand"] - 1
        assert row["bonded"] == c["buckets"][k]["bonded"][r][s]
        if r == 0:
            assert row["diff"] is None or row["diff"] != row["diff"]  # None, or NaN in a DataFrame
        else:
            assert row["diff"] == c["buckets"][k]["diff"][0][s]
    with pytest.raises(SynopsetError) as e:
        client.compare([DATASET], buckets=4)
    assert (e.value.status, e.value.code) == (400, "bad_query")
