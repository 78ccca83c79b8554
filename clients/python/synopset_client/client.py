"""Client(url): the REST API of `synopset serve` (SPEC §5 and §8) as Python calls."""

import csv
import io
import json
import urllib.error
import urllib.parse
import urllib.request


class SynopsetError(Exception):
    """An error answer of the server: HTTP `status` and the `code` and `message` of its error JSON."""

    def __init__(self, status, code, message):
        super().__init__(f"{status} {code}: {message}")
        self.status = status
        self.code = code
        self.message = message


def _number(text):
    try:
        return int(text)
    except ValueError:
        return float(text)


def _table(rows):
    """A pandas DataFrame when pandas is installed, else the rows as they are (a list of dicts)."""
    try:
        import pandas
    except ImportError:
        return rows
    return pandas.DataFrame(rows)


class Client:
    """A SynopSet server at `url` (e.g. "http://127.0.0.1:8080"). Every call raises SynopsetError
    when the server answers with an error."""

    def __init__(self, url, timeout=60.0):
        self.url = url.rstrip("/")
        self.timeout = timeout

    def _get(self, path, **query):
        params = {k: v for k, v in query.items() if v is not None}
        target = self.url + path + ("?" + urllib.parse.urlencode(params) if params else "")
        try:
            with urllib.request.urlopen(target, timeout=self.timeout) as r:
                return r.read()
        except urllib.error.HTTPError as e:
            body = e.read()
            try:
                err = json.loads(body)["error"]
                raise SynopsetError(e.code, err["code"], err["message"]) from None
            except (ValueError, KeyError, TypeError):
                raise SynopsetError(e.code, "http_error", body.decode("utf-8", "replace")) from None

    def _json(self, path, **query):
        return json.loads(self._get(path, **query))

    @staticmethod
    def _dataset(dataset_id):
        return "/api/datasets/" + urllib.parse.quote(dataset_id, safe="")

    def datasets(self):
        """The served datasets: a list of dicts (id, name, ready, frames, nucleotides, strands, ...)."""
        return self._json("/api/datasets")["datasets"]

    def strands(self, dataset_id):
        """Per strand: id, length, circular, sequence, designed, colour, nucleotides_5to3."""
        return self._json(self._dataset(dataset_id) + "/strands")["strands"]

    def synopbond(self, dataset_id, start=None, stop=None, stride=1):
        """The SynopBond table over frames [start, stop): rows of the CSV (`frame, step, s1..sS`, or
        `frame_from, frame_to, s1..` when stride > 1) as a DataFrame, or a list of dicts without pandas."""
        text = self._get(self._dataset(dataset_id) + "/synopbond", format="csv", stride=stride,
                         **{"from": start, "to": stop}).decode("utf-8")
        rows = [{k: _number(v) for k, v in row.items()} for row in csv.DictReader(io.StringIO(text))]
        return _table(rows)

    def compare(self, datasets, clock=None, buckets=None):
        """Runs with the same number of strands lined up on one clock ("step" or "fraction") in `buckets`
        slices: the answer of /api/compare as a dict (datasets, clock, runs, buckets, milestones)."""
        return self._json("/api/compare", datasets=",".join(datasets), clock=clock, buckets=buckets)

    def compare_table(self, datasets, clock=None, buckets=None):
        """The same comparison as rows of its CSV (bucket, clock_from, clock_to, dataset, frame_from,
        frame_to, strand, bonded, correct, diff; None where a run has no frame in the bucket), as a
        DataFrame, or a list of dicts without pandas."""
        text = self._get("/api/compare", datasets=",".join(datasets), clock=clock, buckets=buckets,
                         format="csv").decode("utf-8")
        rows = [{k: v if k == "dataset" else (None if v == "" else _number(v)) for k, v in row.items()}
                for row in csv.DictReader(io.StringIO(text))]
        return _table(rows)

    def bonds(self, dataset_id, frame):
        """One frame's pairs, per-nucleotide statuses and per-strand counts (a dict)."""
        return self._json(f"{self._dataset(dataset_id)}/frames/{int(frame)}/bonds")

    def occupancy(self, dataset_id, start, stop, wrong_partner=False):
        """Per nucleotide, the fraction of frames in [start, stop) bonded to its design partner
        (`correct`), bonded otherwise (`incorrect`) and bonded at all (`bonded`), with `meta` (a dict);
        with `wrong_partner=True` also each one's most frequent wrong partner (-1 if none), which reads
        every frame of the range on the server."""
        return self._json(self._dataset(dataset_id) + "/occupancy", **{"from": start, "to": stop},
                          wrong_partner="true" if wrong_partner else "false")

    def image(self, dataset_id, frame, level, width, height, fmt="png"):
        """A rendered image of the frame at SynoPoint level 1..7: the PNG or JPEG bytes."""
        return self._get(f"{self._dataset(dataset_id)}/frames/{int(frame)}/image", level=level, width=width,
                         height=height, format=fmt)

    def structure(self, dataset_id, frame, fmt="pdb", strands=None, bfactor=None, start=None, stop=None):
        """The frame's atoms as PDB or mmCIF text; `bfactor` "status" or "occupancy" (over [start, stop))."""
        if strands is not None and not isinstance(strands, str):
            strands = ",".join(str(s) for s in strands)
        return self._get(f"{self._dataset(dataset_id)}/frames/{int(frame)}/structure", format=fmt,
                         strands=strands, bfactor=bfactor, **{"from": start, "to": stop}).decode("utf-8")

    def view_url(self, dataset_id, session=None):
        """The page's address for the dataset (and a shared session)."""
        query = {"dataset": dataset_id}
        if session is not None:
            query["session"] = session
        return self.url + "/?" + urllib.parse.urlencode(query)

    def view(self, dataset_id, session=None, width=1000, height=700):
        """The page in a Jupyter cell: an IPython IFrame (needs IPython)."""
        from IPython.display import IFrame

        return IFrame(self.view_url(dataset_id, session), width=width, height=height)
