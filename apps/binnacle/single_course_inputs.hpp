// CLI pieces shared by `actualize` and `accuracy`: the table state (coefficients and λ), the H_k/H forms.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "binnacle/single_course/accuracy.hpp"
#include "binnacle/single_course/directive_force.hpp"
#include "binnacle/record/record.hpp"
#include "binnacle/single_course/single_course.hpp"
#include "cli_common.hpp"

namespace binnacle::cli {

/// --coefficients/--lambda or --record FILE.json (the output of `binnacle analyze --json`).
struct CompassTableOptions {
    std::string coefficients;
    std::optional<double> lambda;
    std::string record;
    void add_to(CLI::App& cmd, bool required);
    /// The table; `required` false returns the ideal compass (all coefficients 0, λ = 1) when nothing is given.
    /// `lambda_from_mean` is set when λ came from the record's lambda_mean.
    CompassTable load(bool required, std::optional<Coefficients>* std_errors = nullptr) const;
};

/// The table of a compass from its latest full adjustment in the compass record (`--vessel`, `--compass`,
/// `--db`): the coefficients, λ (the adjustment's, or `lambda` when given), and the record kept open for
/// whatever the command stores. Throws InputError naming `option` when the compass has no full adjustment
/// or the adjustment has no λ and none is given — unless `require_lambda` is false (a deviation curve needs no
/// λ): λ is then 1 and `lambda_known` false.
struct RecordTable {
    std::unique_ptr<Record> record;
    Vessel vessel;
    Compass compass;
    Adjustment adjustment;
    CompassTable table;
    bool lambda_known = true;
};
RecordTable load_record_table(const std::string& db, const std::string& vessel, const std::string& compass,
                              std::optional<double> lambda, bool read_only, const std::string& option = "--vessel",
                              bool require_lambda = true);

/// The four H_k/H forms with their uncertainty options.
struct HkOptions {
    std::optional<double> ratio;
    std::vector<double> deflector_ashore, deflector_aboard;
    double m_deflector = 0;
    std::vector<double> period_ashore, period_aboard;
    double m_period = 0;
    std::optional<double> hk_nt, h_nt;
    double m_hk_nt = 0, m_h_nt = 0;
    void add_to(CLI::App& cmd);
    /// True when none of the forms was given.
    bool none_given() const {
        return !ratio && deflector_ashore.empty() && deflector_aboard.empty() && period_ashore.empty() &&
               period_aboard.empty() && !hk_nt && !h_nt;
    }
    /// The ratio and its errors; `m_hk`/`m_h` (relative) apply to the plain ratio form.
    DirectiveForceRatio load(double m_hk, double m_h) const;
};

/// Parses a date YYYY-MM-DD into days since 1970-01-01 (binnacle::days_from_iso_date); throws InputError
/// naming the option.
long days_from_date(const std::string& text, const std::string& option);
long today_days();

}  // namespace binnacle::cli
