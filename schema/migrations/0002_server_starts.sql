-- schema/migrations/0002_server_starts.sql - schema version 2: the static part of provenance
-- is stored once per start of wtd instead of once per job.
--
-- Each start of wtd records one row: the solver's name, version, git commit and build flags,
-- the library versions, the host, and the material library and reference calibrations the
-- build carries. A job's provenance row keeps only what belongs to the job (hashes, names of
-- the materials and calibration used, methods, counters, times) and names the start that
-- produced it; GET /v1/jobs/ID/provenance joins the two with the job's resolved case.
-- Rows written before this migration have start_id NULL and are whole documents.

CREATE TABLE server_starts (
    id              INTEGER PRIMARY KEY,
    started_ms      INTEGER NOT NULL,
    provenance_json TEXT    NOT NULL
);

ALTER TABLE provenance ADD COLUMN start_id INTEGER REFERENCES server_starts (id);
--
-- From this version on jobs.resolved_json holds the canonical text of the resolved case
-- (sorted keys, 15 significant digits: wt_case_canonical), the very text whose SHA-256 is
-- case_sha256, so that anyone can check the hash against the stored case.
