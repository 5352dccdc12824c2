-- schema/migrations/0002_compact_writes.sql - schema version 2: fewer and smaller writes
-- per job, for the submission rate under synchronous=FULL.
--
-- 1. The static part of provenance is stored once per start of wtd (server_starts): the
--    solver's name, version, git commit and build flags, the library versions, the host,
--    and the material library and reference calibrations the build carries. A job's
--    provenance row keeps what belongs to the job (hashes, names of the library entries
--    used, methods, counters, times) and names the start that produced it; GET
--    /v1/jobs/ID/provenance joins the two with the job's resolved case. Rows written before
--    this migration have start_id NULL and hold the whole document.
-- 2. The case texts move out of jobs into job_cases, written once: the status changes of a
--    job then rewrite a row of a few hundred bytes instead of one holding both texts.
--    From this version on resolved_json is the canonical text of the resolved case (sorted
--    keys, 15 significant digits: wt_case_canonical), the very text whose SHA-256 is
--    case_sha256.
-- 3. The idempotency index (one live job per hash) becomes job_hashes, keyed by a 64-bit
--    key of the hash (wtd_hash_key(), an SQL function wtd registers: FNV-1a of the text),
--    written when a job is submitted and removed when it fails or is dismissed. The partial
--    unique index on jobs it replaces was rewritten at every status change, at a random
--    place of a large B-tree. Keys may collide: a lookup compares the full hash in jobs.
--    The single writer (server/store.c) keeps one live job per hash.

CREATE TABLE server_starts (
    id              INTEGER PRIMARY KEY,
    started_ms      INTEGER NOT NULL,
    provenance_json TEXT    NOT NULL
);
ALTER TABLE provenance ADD COLUMN start_id INTEGER REFERENCES server_starts (id);

CREATE TABLE job_cases (
    job_id        INTEGER PRIMARY KEY REFERENCES jobs (id),
    case_json     TEXT    NOT NULL,             -- the case as submitted
    resolved_json TEXT    NOT NULL              -- canonical text of the resolved case
);
INSERT INTO job_cases (job_id, case_json, resolved_json) SELECT id, case_json, resolved_json FROM jobs;
ALTER TABLE jobs DROP COLUMN case_json;
ALTER TABLE jobs DROP COLUMN resolved_json;

CREATE TABLE job_hashes (
    k      INTEGER NOT NULL,                    -- wtd_hash_key(jobs.hash)
    job_id INTEGER NOT NULL REFERENCES jobs (id),
    PRIMARY KEY (k, job_id)
) WITHOUT ROWID;
INSERT INTO job_hashes (k, job_id)
    SELECT wtd_hash_key(hash), id FROM jobs WHERE status IN ('accepted', 'running', 'succeeded');
DROP INDEX jobs_live_hash;
