-- schema/migrations/0004_study_keys.sql - schema version 4: the Idempotency-Key of POST
-- /v1/studies, and the lease under which one node expands a study.
--
-- study_keys: a key names the study its first request made, with the fingerprint of that
-- request's document (SHA-256 of the canonical study and the solver version): the same key with
-- the same document answers that study again, with another document 422 idempotency-key-reused
-- (as POST /v1/jobs). expander, expand_until_ms: the node expanding the study and until when
-- its claim holds (renewed while it expands); another node takes the study over only after the
-- lease has run out, so two nodes of one store never submit members of a study at once.

CREATE TABLE study_keys (
    key         TEXT    PRIMARY KEY,
    fingerprint TEXT    NOT NULL,
    study_id    INTEGER NOT NULL REFERENCES studies (id),
    created_ms  INTEGER NOT NULL
) WITHOUT ROWID;

ALTER TABLE studies ADD COLUMN expander TEXT;
ALTER TABLE studies ADD COLUMN expand_until_ms INTEGER NOT NULL DEFAULT 0;
