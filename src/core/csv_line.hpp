// Internal: one line of the CSV files Binnacle reads and writes (the swing, the GNSS legs). Not public API.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace binnacle::detail {

/// The field without its surrounding blanks (spaces, tabs) and, when it is wrapped in them, its quotes.
std::string_view csv_trim(std::string_view s);

/// Splits a CSV line (RFC 4180 quoting: a field in double quotes may hold commas, "" is one quote).
/// Throws InputError for an unterminated quote or text after a closing quote.
std::vector<std::string> csv_split(std::string_view line);

/// A field for CSV output: quoted when it holds a comma, a quote or a carriage return, or begins or ends
/// with a blank (space or tab): what the reader would otherwise split, trim or take for a CR LF line end.
std::string csv_field(const std::string& f);

}  // namespace binnacle::detail

#include <functional>
#include <istream>

namespace binnacle::detail {

/// Reads a CSV text line by line, as every Binnacle CSV reader does: lines of at most `limits.max_line`
/// bytes ("line longer than … bytes: this is not `limits.what`"), no NUL byte, a UTF-8 byte-order mark
/// before the first line and a CR before each LF dropped, blank lines and lines whose first non-blank is
/// '#' skipped, every other line split by csv_split (its InputError gets the line number). The first such
/// line is the header, given to `header`; every later one must have as many fields ("N fields where the
/// header has M") and there may be at most `limits.max_rows` of them ("more than N `limits.rows`: this is
/// not a swing"); each goes to `row`. Errors name `source`. Returns whether there was a header.
struct CsvLimits {
    std::size_t max_line = 4096;
    std::size_t max_rows = 100000;
    const char* what = "a CSV file";  ///< "a swing file"
    const char* rows = "rows";        ///< "observations", "legs"
};
bool read_csv_lines(std::istream& in, const std::string& source, const CsvLimits& limits,
                    const std::function<void(long, std::vector<std::string>&)>& header,
                    const std::function<void(long, std::vector<std::string>&)>& row);

}  // namespace binnacle::detail
