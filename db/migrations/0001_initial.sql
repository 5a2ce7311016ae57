-- Recto catalogue, schema version 1: the book, its folios and sides, capture sessions,
-- master images and PREMIS-style paradata events.

CREATE TABLE book (
  id           INTEGER PRIMARY KEY CHECK (id = 1),   -- one book per catalogue
  title        TEXT NOT NULL,
  institution  TEXT NOT NULL DEFAULT '',
  shelfmark    TEXT NOT NULL DEFAULT '',             -- shelfmark or archive reference
  notes        TEXT NOT NULL DEFAULT '',
  created_utc  TEXT NOT NULL
);

-- Damage is graded 0 (none) to 3 (severe); gelatinisation uses the G0-G3 scale.
CREATE TABLE folio (
  id                 INTEGER PRIMARY KEY,
  label              TEXT NOT NULL UNIQUE,           -- e.g. A1
  folio_group        TEXT NOT NULL DEFAULT '',       -- e.g. the livery company
  position           INTEGER NOT NULL,               -- order within the book
  planar_distortion  INTEGER NOT NULL DEFAULT 0 CHECK (planar_distortion BETWEEN 0 AND 3),
  shrinking          INTEGER NOT NULL DEFAULT 0 CHECK (shrinking BETWEEN 0 AND 3),
  tears              INTEGER NOT NULL DEFAULT 0 CHECK (tears BETWEEN 0 AND 3),
  calcite            INTEGER NOT NULL DEFAULT 0 CHECK (calcite BETWEEN 0 AND 3),
  gelatinisation     INTEGER NOT NULL DEFAULT 0 CHECK (gelatinisation BETWEEN 0 AND 3),
  ink_loss           INTEGER NOT NULL DEFAULT 0 CHECK (ink_loss BETWEEN 0 AND 3),
  damage_notes       TEXT NOT NULL DEFAULT ''
);
CREATE INDEX folio_position ON folio(position);

CREATE TABLE side (
  id        INTEGER PRIMARY KEY,
  folio_id  INTEGER NOT NULL REFERENCES folio(id) ON DELETE CASCADE,
  face      TEXT NOT NULL CHECK (face IN ('recto', 'verso')),
  blank     INTEGER NOT NULL DEFAULT 0 CHECK (blank IN (0, 1)),
  status    TEXT NOT NULL DEFAULT 'new'
            CHECK (status IN ('new', 'captured', 'reconstructed', 'qa_passed', 'qa_failed',
                              'restored', 'exported')),
  UNIQUE (folio_id, face)
);

CREATE TABLE capture_session (
  id           INTEGER PRIMARY KEY,
  side_id      INTEGER NOT NULL REFERENCES side(id) ON DELETE CASCADE,
  started_utc  TEXT NOT NULL,
  operator     TEXT NOT NULL DEFAULT '',
  camera_body  TEXT NOT NULL DEFAULT '',
  lens         TEXT NOT NULL DEFAULT '',
  lighting     TEXT NOT NULL DEFAULT '',
  notes        TEXT NOT NULL DEFAULT ''
);

-- A master photograph; path is relative to the book folder. A file is stored once per book.
CREATE TABLE image (
  id               INTEGER PRIMARY KEY,
  side_id          INTEGER NOT NULL REFERENCES side(id) ON DELETE RESTRICT,
  session_id       INTEGER REFERENCES capture_session(id) ON DELETE SET NULL,
  path             TEXT NOT NULL UNIQUE,
  original_name    TEXT NOT NULL,
  sha256           TEXT NOT NULL UNIQUE CHECK (length(sha256) = 64),
  bytes            INTEGER NOT NULL CHECK (bytes > 0),
  width            INTEGER NOT NULL CHECK (width > 0),
  height           INTEGER NOT NULL CHECK (height > 0),
  format           TEXT NOT NULL,
  make             TEXT NOT NULL DEFAULT '',
  model            TEXT NOT NULL DEFAULT '',
  lens             TEXT NOT NULL DEFAULT '',
  focal_length_mm  REAL,
  exposure_s       REAL,
  f_number         REAL,
  iso              INTEGER,
  taken            TEXT NOT NULL DEFAULT '',         -- EXIF DateTimeOriginal
  role             TEXT NOT NULL DEFAULT 'close-up'
                   CHECK (role IN ('overview', 'close-up', 'macro')),
  imported_utc     TEXT NOT NULL
);
CREATE INDEX image_side ON image(side_id);

-- PREMIS-style paradata: one row per thing Recto did to the book.
CREATE TABLE event (
  id               INTEGER PRIMARY KEY,
  event_type       TEXT NOT NULL,                    -- import, fsck, folio-add, ...
  utc              TEXT NOT NULL,                    -- ISO 8601, UTC
  agent            TEXT NOT NULL,                    -- software name and version
  parameters_json  TEXT NOT NULL DEFAULT '{}',
  input_hashes     TEXT NOT NULL DEFAULT '[]',       -- JSON array of SHA-256
  output_hashes    TEXT NOT NULL DEFAULT '[]',
  outcome          TEXT NOT NULL CHECK (outcome IN ('success', 'partial', 'failure')),
  message          TEXT NOT NULL DEFAULT '',
  folio_id         INTEGER REFERENCES folio(id) ON DELETE SET NULL,
  side_id          INTEGER REFERENCES side(id) ON DELETE SET NULL
);
CREATE INDEX event_side ON event(side_id);
CREATE INDEX event_folio ON event(folio_id);
