-- schema/postgresql/0003_study_keys.sql - schema version 3: the PostgreSQL twin of
-- schema/migrations/0004_study_keys.sql (SQLite): the Idempotency-Key of POST /v1/studies, and
-- the lease (expander, expand_until_ms) under which one node at a time expands a study.

CREATE TABLE study_keys (
    key         TEXT    PRIMARY KEY,
    fingerprint TEXT    NOT NULL,
    study_id    BIGINT  NOT NULL REFERENCES studies (id),
    created_ms  BIGINT  NOT NULL
);

ALTER TABLE studies ADD COLUMN expander TEXT;
ALTER TABLE studies ADD COLUMN expand_until_ms BIGINT NOT NULL DEFAULT 0;
