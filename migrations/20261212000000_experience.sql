-- The object-grasp experience table (paper VI, SPEC.md step 14): one row per planned grasp
-- that was learned, shared by every robot that uses this database.
--
-- The descriptor is 49 little-endian IEEE-754 doubles; the frame and the triplet are JSON
-- text, readable with the sqlite3 shell. The triplet is in the object's normalised frame
-- (centre of mass, principal axes, volume^(1/3)). `content_hash` (SHA-256 of the content,
-- see src/experience/entry.rs) makes imports idempotent. AUTOINCREMENT: a deleted entry's id
-- is never given to another, since robots hold ids to report outcomes.
CREATE TABLE experience (
    id             INTEGER PRIMARY KEY AUTOINCREMENT,
    content_hash   TEXT    NOT NULL UNIQUE,
    descriptor     BLOB    NOT NULL CHECK (length(descriptor) = 392),
    volume         REAL    NOT NULL CHECK (volume > 0),
    center_of_mass TEXT    NOT NULL,
    principal_axes TEXT    NOT NULL,
    contacts       TEXT    NOT NULL,
    quality        REAL    NOT NULL CHECK (quality >= 0),
    mu             REAL    NOT NULL CHECK (mu >= 0),
    planned_as     TEXT    NOT NULL CHECK (planned_as IN ('unknown_simple', 'unknown_complex')),
    robot_id       TEXT,
    created_at     TEXT    NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
    successes      INTEGER NOT NULL DEFAULT 0 CHECK (successes >= 0),
    failures       INTEGER NOT NULL DEFAULT 0 CHECK (failures >= 0)
);

-- Listing a robot's entries (`GET /v1/experiences?robot_id=`), in id order.
CREATE INDEX experience_by_robot ON experience (robot_id, id);
