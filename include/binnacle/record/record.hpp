// binnacle/record/record.hpp -- the vessel's compass record, kept in SQLite (docs/record.md).
//
// The single-course method is only as good as the A, D, E and λ it reads, so they are kept with their
// history: vessels, their compasses, every full adjustment (with each observation as entered, the fitted
// coefficients and standard errors, λ, M N U V, residuals, corrector state) and every actualization.
//
// Safety: WAL journal, synchronous=FULL, foreign keys on, a busy timeout for concurrent readers; every
// change is one transaction (all of it or nothing); PRAGMA quick_check on open; a versioned schema with
// forward migrations (PRAGMA user_version); bound parameters only, never SQL pasted from strings.
// Values are in the units of docs/conventions.md (degrees, nT, dimensionless ratios), each row with the
// binnacle version that computed it.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "binnacle/core/corrector_state.hpp"

struct sqlite3;  // SQLite's connection, kept opaque

namespace binnacle {

/// The schema version this build writes (and migrates older files to).
inline constexpr int record_schema_version = 2;

/// The default file: $XDG_DATA_HOME/binnacle/binnacle.db, else ~/.local/share/binnacle/binnacle.db;
/// BINNACLE_DB overrides both. (The CLI's --db overrides all.)
std::string default_record_path();

/// True when `imo` is a valid IMO ship identification number: "IMO 9074729" or "9074729", seven digits
/// whose first six weighted 7, 6, 5, 4, 3, 2 sum to a number ending in the seventh.
bool valid_imo(const std::string& imo);
/// The seven digits of a valid IMO number ("IMO 9074729" → "9074729"); throws InputError otherwise.
std::string normalize_imo(const std::string& imo);

struct Vessel {
    std::int64_t id = 0;
    std::string name;
    std::string imo;        ///< seven digits, or empty
    std::string call_sign;  ///< or empty
    std::string note;
};

enum class CompassRole { standard, steering, spare };
std::string to_string(CompassRole r);
CompassRole compass_role_from(const std::string& text);  ///< throws InputError

struct Compass {
    std::int64_t id = 0;
    std::int64_t vessel_id = 0;
    std::string name;       ///< how the crew calls it: "standard", "steering", "bridge wing"; unique per vessel
    CompassRole role = CompassRole::standard;
    std::string make, serial, position;
};

/// One observation of a full adjustment's swing, as entered.
struct RecordedObservation {
    double compass_course = 0;            ///< degrees
    double deviation = 0;                 ///< degrees, east positive
    std::optional<double> hk_ratio;       ///< H_k/H
    std::string source;                   ///< how δ was found: "leading line", "sun", …
    std::string note;
    double fitted = 0, residual = 0;      ///< degrees: the fitted curve and observed − fitted
};

struct Adjustment {
    std::int64_t id = 0;
    std::string uid;                   ///< stable identity across export/import (32 hex digits)
    std::int64_t compass_id = 0;
    std::string date;                  ///< YYYY-MM-DD
    std::string place;
    std::optional<double> latitude, longitude;  ///< degrees, north and east positive
    std::string adjuster;
    std::optional<double> H_nT, Z_nT;  ///< Earth's field at the place, nT
    double A = 0, B = 0, C = 0, D = 0, E = 0;   ///< degrees (exact × 180/π)
    std::optional<double> se_A, se_B, se_C, se_D, se_E;  ///< standard errors, degrees
    std::optional<double> lambda, lambda_mean, lambda_se;
    double M = 0, N = 1, U = 0, V = 1;  ///< M, U degrees; N, V dimensionless
    double residual_rms = 0;           ///< degrees
    std::optional<double> sigma;       ///< degrees
    std::string correctors_text;       ///< free text where no structure fits
    std::string note;
    std::string source;                ///< the swing file's name
    std::string software_version;
    std::string recorded_utc;          ///< ISO 8601, when stored
    std::vector<RecordedObservation> observations;
    std::vector<CorrectorState> correctors;
};

struct Actualization {
    std::int64_t id = 0;
    std::string uid;
    std::int64_t compass_id = 0;
    std::string adjustment_uid;        ///< the full adjustment whose table was restored
    std::string date;                  ///< YYYY-MM-DD
    std::optional<double> latitude, longitude;
    double compass_course = 0, deviation = 0;   ///< degrees
    std::string deviation_source;
    std::string hk_method, hk_detail;
    double hk_ratio = 1;
    double m_hk = 0, m_h = 0;          ///< relative
    double lambda = 1;
    double B = 0, C = 0, dB = 0, dC = 0, B_simplified = 0, C_simplified = 0;  ///< degrees
    double target_reading = 0, target_hk_ratio = 1;  ///< degrees, ratio
    std::optional<double> m_dB, m_dC;  ///< degrees
    std::string observer;
    std::string corrector_moves;       ///< what was done, in words
    std::string note;
    std::string software_version;
    std::string recorded_utc;
};

/// The compass record. Not copyable; one connection. Throws InputError for a file that is not a sound
/// Binnacle record (damaged, not SQLite, a newer schema), with the path and the reason.
class Record {
public:
    enum class Mode { read_only, read_write };
    /// Opens (read_write: creating it and its directory if needed, and migrating) the record at `path`.
    /// read_only on a missing file gives an empty record without creating anything.
    Record(const std::string& path, Mode mode);
    ~Record();
    Record(const Record&) = delete;
    Record& operator=(const Record&) = delete;

    const std::string& path() const noexcept { return path_; }
    int schema_version() const;

    /// All changes between begin() and commit() are one transaction; a Transaction that is destroyed
    /// without commit() rolls back.
    class Transaction {
    public:
        explicit Transaction(Record& r);
        ~Transaction();
        void commit();
        Transaction(const Transaction&) = delete;
        Transaction& operator=(const Transaction&) = delete;

    private:
        Record* r_;
        bool done_ = false;
    };

    /// A consistent read: everything read while a Snapshot lives sees one state of the record, whatever
    /// writers commit meanwhile (WAL readers do not block writers).
    class Snapshot {
    public:
        explicit Snapshot(const Record& r);
        ~Snapshot();
        Snapshot(const Snapshot&) = delete;
        Snapshot& operator=(const Snapshot&) = delete;

    private:
        ::sqlite3* db_;
        bool open_ = false;
    };

    std::int64_t add_vessel(const Vessel& v);
    std::vector<Vessel> vessels() const;
    /// By id ("#3" or "3"), IMO number or exact name; throws InputError naming `key` if none or ambiguous.
    Vessel find_vessel(const std::string& key) const;

    std::int64_t add_compass(const Compass& c);
    std::vector<Compass> compasses(std::int64_t vessel_id) const;
    /// By name or id within the vessel; with an empty key, the vessel's only compass (or its standard one).
    Compass find_compass(std::int64_t vessel_id, const std::string& key) const;

    /// Adds the adjustment with its observations and correctors, all or nothing (a savepoint), inside the
    /// caller's transaction if there is one. Assigns uid if empty.
    std::int64_t add_adjustment(Adjustment a);
    std::vector<Adjustment> adjustments(std::int64_t compass_id) const;  ///< oldest first, with observations
    std::optional<Adjustment> latest_adjustment(std::int64_t compass_id) const;

    std::int64_t add_actualization(Actualization a);
    std::vector<Actualization> actualizations(std::int64_t compass_id) const;  ///< oldest first

    /// The whole record, or one vessel, as JSON (docs/record.md): deterministic, doubles exact.
    std::string export_json(std::optional<std::int64_t> vessel_id = std::nullopt) const;
    /// Imports an export in one transaction; refuses (InputError, nothing written) a bad file or any
    /// vessel already in the record (same IMO number, or same name without one), or a duplicate uid.
    /// Returns the number of vessels imported.
    int import_json(const std::string& text, const std::string& source);

    struct Impl;

private:
    void publish_pending();
    std::string path_;
    std::unique_ptr<Impl> impl_;
};

/// Validity of a compass's table (docs/record.md §Validity).
struct StatusOptions {
    double actualization_period_years = 1.0;  ///< the table is good this long after a check
    double adjustment_period_years = 2.0;     ///< a full adjustment is due this long after the last
    double max_prolongation_years = 5.0;      ///< the seed: 4–5 years of actualizations at most
    double drift_limit_deg = 2.0;             ///< warn when |ΔB| or |ΔC| of the last actualization exceeds it
    double accuracy_limit_deg = 1.0;          ///< warn when m_ΔB or m_ΔC of the last actualization exceeds it
    long today_days = 0;                      ///< days since 1970-01-01 (the caller's "today")
};

struct CompassStatus {
    Compass compass;
    std::optional<Adjustment> last_adjustment;        ///< without observations
    std::optional<Actualization> last_actualization;  ///< since the last adjustment
    std::optional<double> adjustment_age_years, actualization_age_years;
    std::string state;        ///< "valid", "prolonged", "actualization due", "full adjustment due", "no table"
    std::string valid_until;  ///< YYYY-MM-DD, or empty
    std::vector<std::string> warnings;
};
std::vector<CompassStatus> record_status(const Record& r, std::int64_t vessel_id, const StatusOptions& o);

/// Days since 1970-01-01 for "YYYY-MM-DD"; throws InputError naming `field`.
long days_from_iso_date(const std::string& date, const std::string& field);
std::string iso_date_from_days(long days);

}  // namespace binnacle

namespace binnacle {
/// For migration tests: creates an empty record at `path` with the schema of `version` (1 …
/// record_schema_version) and no migration beyond it. Refuses an existing file.
void create_record_at_schema(const std::string& path, int version);
}  // namespace binnacle
