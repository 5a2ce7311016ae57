-- Recto catalogue, schema version 2: what processing made of a side — reconstructions with
-- their camera poses, quality reports, restoration constraint revisions and restorations —
-- and the book's quality thresholds and nominal x-height. Folders are relative to the book.

ALTER TABLE book ADD COLUMN quality_min_dpi REAL NOT NULL DEFAULT 300 CHECK (quality_min_dpi > 0);
ALTER TABLE book ADD COLUMN quality_ideal_dpi REAL NOT NULL DEFAULT 600 CHECK (quality_ideal_dpi > 0);
ALTER TABLE book ADD COLUMN quality_pass_fraction REAL NOT NULL DEFAULT 0.95
  CHECK (quality_pass_fraction > 0 AND quality_pass_fraction <= 1);
ALTER TABLE book ADD COLUMN nominal_x_height_mm REAL CHECK (nominal_x_height_mm IS NULL OR nominal_x_height_mm > 0);

-- One reconstruction run of a side: derived/<side>/<run>/ with sparse/, dense/, mesh/,
-- texture/, provenance/, report.json and log/.
CREATE TABLE reconstruction (
  id                     INTEGER PRIMARY KEY,
  side_id                INTEGER NOT NULL REFERENCES side(id) ON DELETE CASCADE,
  folder                 TEXT NOT NULL UNIQUE,
  created_utc            TEXT NOT NULL,
  agent                  TEXT NOT NULL,
  colmap_version         TEXT NOT NULL DEFAULT '',
  parameters_json        TEXT NOT NULL DEFAULT '{}',
  images                 INTEGER NOT NULL CHECK (images >= 0),
  registered_images      INTEGER NOT NULL CHECK (registered_images >= 0),
  sparse_points          INTEGER NOT NULL DEFAULT 0,
  dense_points           INTEGER NOT NULL DEFAULT 0,
  triangles              INTEGER NOT NULL DEFAULT 0,
  reprojection_error_px  REAL,
  mm_per_unit            REAL,
  scale_uncertainty      REAL,                          -- relative (0.01 = 1 %)
  scale_source           TEXT NOT NULL DEFAULT '',      -- colour-checker, two-points, none
  timings_json           TEXT NOT NULL DEFAULT '{}',    -- seconds per step
  output_hashes_json     TEXT NOT NULL DEFAULT '{}'     -- relative path -> SHA-256
);
CREATE INDEX reconstruction_side ON reconstruction(side_id);

-- A registered camera of a reconstruction, in its metric frame (COLMAP conventions: the
-- rotation q and translation t map world to camera).
CREATE TABLE camera_pose (
  id                 INTEGER PRIMARY KEY,
  reconstruction_id  INTEGER NOT NULL REFERENCES reconstruction(id) ON DELETE CASCADE,
  image_id           INTEGER REFERENCES image(id) ON DELETE SET NULL,
  image_name         TEXT NOT NULL,
  camera_model       TEXT NOT NULL,
  width              INTEGER NOT NULL CHECK (width > 0),
  height             INTEGER NOT NULL CHECK (height > 0),
  params_json        TEXT NOT NULL,
  qw REAL NOT NULL, qx REAL NOT NULL, qy REAL NOT NULL, qz REAL NOT NULL,
  tx REAL NOT NULL, ty REAL NOT NULL, tz REAL NOT NULL,
  UNIQUE (reconstruction_id, image_name)
);

-- The QA figures of a reconstruction against the book's thresholds at the time.
CREATE TABLE quality_report (
  id                   INTEGER PRIMARY KEY,
  side_id              INTEGER NOT NULL REFERENCES side(id) ON DELETE CASCADE,
  reconstruction_id    INTEGER REFERENCES reconstruction(id) ON DELETE CASCADE,
  created_utc          TEXT NOT NULL,
  verdict              TEXT NOT NULL CHECK (verdict IN ('fail', 'pass', 'ideal')),
  area_mm2             REAL NOT NULL,
  unseen_area_mm2      REAL NOT NULL DEFAULT 0,
  fraction_minimum     REAL NOT NULL,
  fraction_ideal       REAL NOT NULL,
  percentile5_dpi      REAL NOT NULL,
  median_dpi           REAL NOT NULL,
  median_anisotropy    REAL NOT NULL,
  thresholds_json      TEXT NOT NULL,
  histograms_json      TEXT NOT NULL,
  worst_regions_json   TEXT NOT NULL DEFAULT '[]',
  folder               TEXT NOT NULL DEFAULT ''         -- the report's files
);
CREATE INDEX quality_report_side ON quality_report(side_id);

-- Each saved state of a side's restoration constraints (the file is kept, never rewritten).
CREATE TABLE constraint_revision (
  id            INTEGER PRIMARY KEY,
  side_id       INTEGER NOT NULL REFERENCES side(id) ON DELETE CASCADE,
  revision      INTEGER NOT NULL CHECK (revision >= 1),
  created_utc   TEXT NOT NULL,
  author        TEXT NOT NULL DEFAULT '',
  file          TEXT NOT NULL,
  sha256        TEXT NOT NULL CHECK (length(sha256) = 64),
  counts_json   TEXT NOT NULL DEFAULT '{}',
  UNIQUE (side_id, revision)
);

CREATE TABLE restoration (
  id                      INTEGER PRIMARY KEY,
  side_id                 INTEGER NOT NULL REFERENCES side(id) ON DELETE CASCADE,
  reconstruction_id       INTEGER REFERENCES reconstruction(id) ON DELETE SET NULL,
  constraint_revision_id  INTEGER REFERENCES constraint_revision(id) ON DELETE SET NULL,
  folder                  TEXT NOT NULL UNIQUE,
  created_utc             TEXT NOT NULL,
  agent                   TEXT NOT NULL,
  parameters_json         TEXT NOT NULL DEFAULT '{}',
  energy                  REAL,
  min_jacobian_det        REAL,
  flipped                 INTEGER NOT NULL DEFAULT 0,
  report_json             TEXT NOT NULL DEFAULT '{}',
  output_hashes_json      TEXT NOT NULL DEFAULT '{}'
);
CREATE INDEX restoration_side ON restoration(side_id);
