#!/usr/bin/env python3
"""wtclient - a client of the woundtract service (Python 3 standard library only).

    from wtclient import Client
    c = Client("http://127.0.0.1:8080")             # token="..." when the server has one
    job = c.submit({"projectile": {...}, "impact": {...}})
    c.wait(job["id"])                               # raises JobFailed unless it succeeds
    tract = c.output(job["id"], "tract")            # dict, as key "tract" of the result
    csv = c.output(job["id"], "trajectory", "csv")  # str

Errors of the server raise WtError with .status, .code, .message, .path (JSON pointer of the
offending case field for 422) and .retry_after (429/503). Command line:
    python3 wtclient.py [--url URL] [--token-file F] submit|status|wait|results|output|list|cancel|study ...
Studies: submit_study(), study(), wait_study(), study_table(), study_analysis(), cancel_study(),
study_members().
"""
import json
import sys
import time
import urllib.error
import urllib.parse
import urllib.request

__all__ = ["Client", "WtError", "JobFailed"]


class WtError(Exception):
    """An error answer of the server (or no answer: status 0)."""

    def __init__(self, status, code, message, path=None, retry_after=None):
        super().__init__(f"{status} {code}: {message}" + (f" (at {path})" if path else ""))
        self.status, self.code, self.message, self.path, self.retry_after = status, code, message, path, retry_after


class JobFailed(Exception):
    """wait() found the job failed or dismissed; .job is its statusInfo."""

    def __init__(self, job):
        super().__init__(f"job {job.get('id')} {job.get('status')}: {job.get('message', '')}")
        self.job = job


class Client:
    def __init__(self, url="http://127.0.0.1:8080", token=None, timeout=30.0):
        self.url = url.rstrip("/")
        self.token = token
        self.timeout = timeout

    # ---- transport ----
    def _request(self, method, path, body=None, headers=None, raw=False):
        h = dict(headers or {})
        if self.token and method != "GET":
            h["Authorization"] = "Bearer " + self.token
        data = None
        if body is not None:
            if isinstance(body, (dict, list)):
                data = json.dumps(body, allow_nan=False).encode()
                h.setdefault("Content-Type", "application/json")
            elif isinstance(body, str):
                data = body.encode()
            else:
                data = body
        req = urllib.request.Request(self.url + path, data=data, method=method, headers=h)
        try:
            with urllib.request.urlopen(req, timeout=self.timeout) as r:
                payload = r.read()
                status, ctype = r.status, r.headers.get("Content-Type", "")
        except urllib.error.HTTPError as e:
            payload = e.read()
            try:
                err = json.loads(payload)["error"]
            except (ValueError, KeyError, TypeError):
                err = {"code": "http", "message": payload.decode(errors="replace")[:200]}
            ra = e.headers.get("Retry-After")
            raise WtError(e.code, err.get("code"), err.get("message"), err.get("path"),
                          int(ra) if ra and ra.isdigit() else None) from None
        except (urllib.error.URLError, OSError) as e:
            raise WtError(0, "unreachable", str(e)) from None
        if raw or not ctype.startswith("application/json"):
            return status, payload
        return status, json.loads(payload)

    # ---- jobs ----
    def submit(self, case, idempotency_key=None, retries=0):
        """Submits a case (dict, or JSON text); returns the statusInfo of the new or existing
        job (key "created" tells which). Retries 429/503 up to `retries` times, waiting
        Retry-After seconds."""
        headers = {"Idempotency-Key": idempotency_key} if idempotency_key else {}
        if isinstance(case, str):
            headers["Content-Type"] = "application/json"
        for attempt in range(retries + 1):
            try:
                status, job = self._request("POST", "/v1/jobs", case, headers)
                job["created"] = status == 201
                return job
            except WtError as e:
                if e.status not in (429, 503) or attempt == retries:
                    raise
                time.sleep(e.retry_after or 1)

    def status(self, job_id):
        return self._request("GET", f"/v1/jobs/{int(job_id)}")[1]

    def wait(self, job_id, timeout=600.0, poll=0.05):
        """Polls until the job finishes; returns its statusInfo when it succeeded, raises
        JobFailed when it failed or was dismissed, TimeoutError after timeout seconds."""
        end = time.monotonic() + timeout
        while True:
            job = self.status(job_id)
            if job["status"] == "succeeded":
                return job
            if job["status"] in ("failed", "dismissed"):
                raise JobFailed(job)
            if time.monotonic() > end:
                raise TimeoutError(f"job {job_id} still {job['status']} after {timeout} s")
            time.sleep(poll)
            poll = min(poll * 2, 1.0)

    def results(self, job_id):
        return self._request("GET", f"/v1/jobs/{int(job_id)}/results")[1]

    def output(self, job_id, section, fmt="json"):
        """One section of the result: a dict for json, str for csv/vtk, bytes for stl."""
        status, body = self._request("GET", f"/v1/jobs/{int(job_id)}/{section}.{fmt}", raw=fmt != "json")
        if fmt == "json":
            return body
        return body if fmt == "stl" else body.decode()

    def provenance(self, job_id):
        return self._request("GET", f"/v1/jobs/{int(job_id)}/provenance")[1]

    def cancel(self, job_id):
        return self._request("DELETE", f"/v1/jobs/{int(job_id)}")[1]

    def jobs(self, status=None, page=100):
        """Every job (optionally of one status), following the pages."""
        after = None
        while True:
            q = {"limit": page}
            if status:
                q["status"] = status
            if after:
                q["after"] = after
            doc = self._request("GET", "/v1/jobs?" + urllib.parse.urlencode(q))[1]
            yield from doc["jobs"]
            if not any(link["rel"] == "next" for link in doc["links"]):
                return
            after = doc["jobs"][-1]["id"]

    # ---- studies ----
    def submit_study(self, study, idempotency_key=None):
        """Submits a study (dict, or JSON text); returns its status (key "created": new or not).
        With idempotency_key the same key and document name the same study again; the key with
        another document raises WtError 422 (idempotency-key-reused)."""
        headers = {"Content-Type": "application/json"} if isinstance(study, str) else {}
        if idempotency_key:
            headers["Idempotency-Key"] = idempotency_key
        status, doc = self._request("POST", "/v1/studies", study, headers)
        doc["created"] = status == 201
        return doc

    def study(self, study_id):
        """{id, status, progress, members: {total, accepted, running, succeeded, failed, dismissed}, ...}"""
        return self._request("GET", f"/v1/studies/{int(study_id)}")[1]

    def studies(self):
        return self._request("GET", "/v1/studies")[1]["studies"]

    def wait_study(self, study_id, timeout=3600.0, poll=0.2):
        """Polls until every member is done; returns the study's status document (its status
        is succeeded, failed - some member failed - or dismissed); TimeoutError after timeout."""
        end = time.monotonic() + timeout
        while True:
            doc = self.study(study_id)
            if doc["status"] in ("succeeded", "failed", "dismissed"):
                return doc
            if time.monotonic() > end:
                raise TimeoutError(f"study {study_id} still {doc['status']} after {timeout} s")
            time.sleep(poll)
            poll = min(poll * 1.5, 2.0)

    def study_table(self, study_id):
        """The member table as CSV text (member, job, status, inputs in SI, responses)."""
        return self._request("GET", f"/v1/studies/{int(study_id)}/table.csv", raw=True)[1].decode()

    def study_analysis(self, study_id):
        return self._request("GET", f"/v1/studies/{int(study_id)}/analysis")[1]

    def cancel_study(self, study_id):
        return self._request("DELETE", f"/v1/studies/{int(study_id)}")[1]

    def study_members(self, study_id, page=1000):
        """The member jobs of a study, following the pages of GET /v1/jobs?study=ID."""
        after = None
        while True:
            q = {"limit": page, "study": int(study_id)}
            if after:
                q["after"] = after
            doc = self._request("GET", "/v1/jobs?" + urllib.parse.urlencode(q))[1]
            yield from doc["jobs"]
            if not any(link["rel"] == "next" for link in doc["links"]):
                return
            after = doc["jobs"][-1]["id"]

    # ---- library ----
    def materials(self, name=None):
        if name:
            return self._request("GET", "/v1/materials/" + urllib.parse.quote(name))[1]
        return self._request("GET", "/v1/materials")[1]["materials"]

    def calibrate(self, csv_text, select=None):
        body = {"csv": csv_text}
        if select:
            body["select"] = select
        return self._request("POST", "/v1/calibrations", body)[1]


def _main(argv):
    import argparse

    ap = argparse.ArgumentParser(prog="wtclient.py", description="woundtract service client")
    ap.add_argument("--url", default="http://127.0.0.1:8080")
    ap.add_argument("--token-file")
    sub = ap.add_subparsers(dest="cmd", required=True)
    s = sub.add_parser("submit"); s.add_argument("case"); s.add_argument("--key")
    for name in ("status", "results", "provenance", "cancel"):
        sub.add_parser(name).add_argument("id")
    w = sub.add_parser("wait"); w.add_argument("id"); w.add_argument("--timeout", type=float, default=600)
    o = sub.add_parser("output"); o.add_argument("id"); o.add_argument("section"); o.add_argument("--format", default="json")
    ls = sub.add_parser("list"); ls.add_argument("--status")
    st = sub.add_parser("study", help="submit a study, wait, print its analysis")
    st.add_argument("study"); st.add_argument("--table"); st.add_argument("--timeout", type=float, default=3600)
    a = ap.parse_args(argv)
    token = open(a.token_file).read().strip() if a.token_file else None
    c = Client(a.url, token)
    try:
        if a.cmd == "submit":
            with open(a.case) as f:
                print(c.submit(f.read(), a.key)["id"])
        elif a.cmd == "wait":
            print(c.wait(a.id, a.timeout)["status"])
        elif a.cmd == "output":
            out = c.output(a.id, a.section, a.format)
            print(json.dumps(out) if isinstance(out, dict) else out)
        elif a.cmd == "study":
            with open(a.study) as f:
                sid = c.submit_study(f.read())["id"]
            done = c.wait_study(sid, a.timeout)
            if a.table:
                with open(a.table, "w") as f:
                    f.write(c.study_table(sid))
            print(json.dumps(c.study_analysis(sid), indent=2))
            if done["status"] != "succeeded":
                return 1
        elif a.cmd == "list":
            for j in c.jobs(a.status):
                print(j["id"], j["status"])
        else:
            print(json.dumps(getattr(c, a.cmd)(a.id)))
    except WtError as e:
        print(f"wtclient: {e}", file=sys.stderr)
        return 3 if 400 <= e.status < 500 and e.status != 429 else 4
    except JobFailed as e:
        print(f"wtclient: {e}", file=sys.stderr)
        return 1
    except TimeoutError as e:
        print(f"wtclient: {e}", file=sys.stderr)
        return 5
    return 0


if __name__ == "__main__":
    sys.exit(_main(sys.argv[1:]))
