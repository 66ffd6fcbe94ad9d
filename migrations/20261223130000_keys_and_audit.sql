-- Trust (docs/method.md, "Trust"): API keys, the audit trail, and who reported which outcome.
-- The same tables as migrations/postgres/ of the same version; times are
-- Unix seconds (keys) and milliseconds (audit), UTC.
--
-- A key's token is shown once, when it is made; only its SHA-256 is kept (lowercase hex).
-- `scopes` is a comma list of plan, learn, report, read, admin. `robot_id`, when set, is
-- stamped on everything the key stores and reports. `rate` (requests per second) and `burst`
-- bound the key's token bucket; NULL rate: no limit.
CREATE TABLE api_key (
    id         INTEGER PRIMARY KEY AUTOINCREMENT,
    name       TEXT,
    token_hash TEXT    NOT NULL UNIQUE CHECK (length(token_hash) = 64),
    scopes     TEXT    NOT NULL,
    robot_id   TEXT,
    rate       REAL    CHECK (rate IS NULL OR rate > 0),
    burst      INTEGER CHECK (burst IS NULL OR burst >= 1),
    created_at INTEGER NOT NULL,
    expires_at INTEGER,
    revoked_at INTEGER
);

-- Deletes, imports, key creation and revocation, entries passed over: who, what, when.
-- `key_id` is the acting key (NULL with auth off or from the command line); `detail` is a
-- JSON object.
CREATE TABLE audit_event (
    id       INTEGER PRIMARY KEY AUTOINCREMENT,
    at_ms    INTEGER NOT NULL,
    action   TEXT    NOT NULL,
    key_id   INTEGER,
    robot_id TEXT,
    target   TEXT,
    detail   TEXT    NOT NULL DEFAULT '{}'
);

-- One row per failure reported on an entry, per reporter (a robot a key is bound to, or an
-- unbound key): an entry is passed over only on failures of two reporters, or of an admin.
CREATE TABLE outcome_failure (
    experience_id INTEGER NOT NULL REFERENCES experience (id) ON DELETE CASCADE,
    reporter      TEXT    NOT NULL,
    PRIMARY KEY (experience_id, reporter)
);

-- Distinct reporters of failures on the entry, 2 at most (an admin's failure counts 2).
ALTER TABLE experience ADD COLUMN failure_reporters INTEGER NOT NULL DEFAULT 0;

-- Failures reported before keys existed came from callers that were all trusted alike.
UPDATE experience SET failure_reporters = 2 WHERE failures > 0;
