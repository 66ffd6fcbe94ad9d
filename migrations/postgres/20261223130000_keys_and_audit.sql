-- Trust (docs/method.md, "Trust"): API keys, the audit trail, and who reported which outcome,
-- as SQLite keeps them (migrations/20261223130000_keys_and_audit.sql), shared by every
-- replica on this database. Times are Unix seconds (keys) and milliseconds (audit), UTC.
--
-- A key's token is shown once, when it is made; only its SHA-256 is kept (lowercase hex).
-- `scopes` is a comma list of plan, learn, report, read, admin. `robot_id`, when set, is
-- stamped on everything the key stores and reports. `rate` (requests per second) and `burst`
-- bound the key's token bucket; NULL rate: no limit.
CREATE TABLE api_key (
    id         bigint           GENERATED ALWAYS AS IDENTITY PRIMARY KEY,
    name       text,
    token_hash text             NOT NULL UNIQUE CHECK (length(token_hash) = 64),
    scopes     text             NOT NULL,
    robot_id   text,
    rate       double precision CHECK (rate IS NULL OR rate > 0),
    burst      bigint           CHECK (burst IS NULL OR burst >= 1),
    created_at bigint           NOT NULL,
    expires_at bigint,
    revoked_at bigint
);

-- Deletes, imports, key creation and revocation, entries passed over: who, what, when.
-- `key_id` is the acting key (NULL with auth off or from the command line); `detail` is a
-- JSON object (as text, like SQLite's).
CREATE TABLE audit_event (
    id       bigint GENERATED ALWAYS AS IDENTITY PRIMARY KEY,
    at_ms    bigint NOT NULL,
    action   text   NOT NULL,
    key_id   bigint,
    robot_id text,
    target   text,
    detail   text   NOT NULL DEFAULT '{}'
);

-- One row per failure reported on an entry, per reporter (a robot a key is bound to, or an
-- unbound key): an entry is passed over only on failures of two reporters, or of an admin.
CREATE TABLE outcome_failure (
    experience_id bigint NOT NULL REFERENCES experience (id) ON DELETE CASCADE,
    reporter      text   NOT NULL,
    PRIMARY KEY (experience_id, reporter)
);

-- Distinct reporters of failures on the entry, 2 at most (an admin's failure counts 2).
ALTER TABLE experience ADD COLUMN failure_reporters bigint NOT NULL DEFAULT 0
    CHECK (failure_reporters BETWEEN 0 AND 2);

-- Failures reported before keys existed came from callers that were all trusted alike.
UPDATE experience SET failure_reporters = 2 WHERE failures > 0;
