-- The database's own record: one row, written when the database is created. `GET /readyz`
-- reads it to check that the database answers and is migrated.
CREATE TABLE instance (
    id         INTEGER PRIMARY KEY CHECK (id = 1),
    created_at TEXT    NOT NULL DEFAULT (datetime('now'))
);

INSERT INTO instance (id) VALUES (1);
