// Internal: the record's schema, one script per version (docs/record.md). Never edit a released
// version's script: add the next one.
#pragma once

namespace binnacle::detail {

/// Version 1: vessels, compasses, full adjustments with their observations, actualizations.
inline constexpr const char* record_schema_v1 = R"sql(
CREATE TABLE vessel (
  id               INTEGER PRIMARY KEY,
  name             TEXT NOT NULL CHECK (length(name) BETWEEN 1 AND 200),
  imo              TEXT UNIQUE CHECK (imo IS NULL OR length(imo) = 7),
  call_sign        TEXT NOT NULL DEFAULT '',
  note             TEXT NOT NULL DEFAULT '',
  software_version TEXT NOT NULL,
  recorded_utc     TEXT NOT NULL
) STRICT;
CREATE TABLE compass (
  id               INTEGER PRIMARY KEY,
  vessel_id        INTEGER NOT NULL REFERENCES vessel(id) ON DELETE RESTRICT,
  name             TEXT NOT NULL CHECK (length(name) BETWEEN 1 AND 200),
  role             TEXT NOT NULL CHECK (role IN ('standard', 'steering', 'spare')),
  make             TEXT NOT NULL DEFAULT '',
  serial           TEXT NOT NULL DEFAULT '',
  position         TEXT NOT NULL DEFAULT '',
  software_version TEXT NOT NULL,
  recorded_utc     TEXT NOT NULL,
  UNIQUE (vessel_id, name)
) STRICT;
CREATE TABLE adjustment (
  id                INTEGER PRIMARY KEY,
  uid               TEXT NOT NULL UNIQUE,
  compass_id        INTEGER NOT NULL REFERENCES compass(id) ON DELETE RESTRICT,
  date              TEXT NOT NULL,
  place             TEXT NOT NULL DEFAULT '',
  latitude          REAL,
  longitude         REAL,
  adjuster          TEXT NOT NULL DEFAULT '',
  h_nt              REAL,
  z_nt              REAL,
  a REAL NOT NULL, b REAL NOT NULL, c REAL NOT NULL, d REAL NOT NULL, e REAL NOT NULL,
  se_a REAL, se_b REAL, se_c REAL, se_d REAL, se_e REAL,
  lambda            REAL,
  lambda_mean       REAL,
  lambda_se         REAL,
  m REAL NOT NULL, n REAL NOT NULL, u REAL NOT NULL, v REAL NOT NULL,
  residual_rms      REAL NOT NULL,
  sigma             REAL,
  correctors_text   TEXT NOT NULL DEFAULT '',
  note              TEXT NOT NULL DEFAULT '',
  source            TEXT NOT NULL DEFAULT '',
  observation_count INTEGER NOT NULL,
  software_version  TEXT NOT NULL,
  recorded_utc      TEXT NOT NULL
) STRICT;
CREATE TABLE observation (
  id             INTEGER PRIMARY KEY,
  adjustment_id  INTEGER NOT NULL REFERENCES adjustment(id) ON DELETE CASCADE,
  seq            INTEGER NOT NULL,
  compass_course REAL NOT NULL,
  deviation      REAL NOT NULL,
  hk_ratio       REAL,
  source         TEXT NOT NULL DEFAULT '',
  note           TEXT NOT NULL DEFAULT '',
  fitted         REAL NOT NULL,
  residual       REAL NOT NULL,
  UNIQUE (adjustment_id, seq)
) STRICT;
CREATE TABLE actualization (
  id               INTEGER PRIMARY KEY,
  uid              TEXT NOT NULL UNIQUE,
  compass_id       INTEGER NOT NULL REFERENCES compass(id) ON DELETE RESTRICT,
  adjustment_uid   TEXT NOT NULL REFERENCES adjustment(uid),
  date             TEXT NOT NULL,
  latitude         REAL,
  longitude        REAL,
  compass_course   REAL NOT NULL,
  deviation        REAL NOT NULL,
  deviation_source TEXT NOT NULL DEFAULT '',
  hk_method        TEXT NOT NULL,
  hk_detail        TEXT NOT NULL DEFAULT '',
  hk_ratio         REAL NOT NULL,
  m_hk             REAL NOT NULL,
  m_h              REAL NOT NULL,
  lambda           REAL NOT NULL,
  b REAL NOT NULL, c REAL NOT NULL, db REAL NOT NULL, dc REAL NOT NULL,
  b_simplified REAL NOT NULL, c_simplified REAL NOT NULL,
  target_reading   REAL NOT NULL,
  target_hk_ratio  REAL NOT NULL,
  m_db REAL, m_dc REAL,
  observer         TEXT NOT NULL DEFAULT '',
  corrector_moves  TEXT NOT NULL DEFAULT '',
  note             TEXT NOT NULL DEFAULT '',
  software_version TEXT NOT NULL,
  recorded_utc     TEXT NOT NULL
) STRICT;
CREATE INDEX compass_by_vessel ON compass(vessel_id);
CREATE INDEX adjustment_by_compass ON adjustment(compass_id, date);
CREATE INDEX actualization_by_compass ON actualization(compass_id, date);
)sql";

/// Version 2: the corrector state after an adjustment gets its own rows (version 1 kept it as free
/// text in adjustment.correctors_text, which stays).
inline constexpr const char* record_schema_v2 = R"sql(
CREATE TABLE corrector (
  id            INTEGER PRIMARY KEY,
  adjustment_id INTEGER NOT NULL REFERENCES adjustment(id) ON DELETE CASCADE,
  seq           INTEGER NOT NULL,
  kind          TEXT NOT NULL CHECK (length(kind) BETWEEN 1 AND 200),
  count         INTEGER,
  side          TEXT NOT NULL DEFAULT '',
  position      TEXT NOT NULL DEFAULT '',
  note          TEXT NOT NULL DEFAULT '',
  UNIQUE (adjustment_id, seq)
) STRICT;
)sql";

}  // namespace binnacle::detail
