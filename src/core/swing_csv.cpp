#include "binnacle/core/swing_csv.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <istream>
#include <optional>
#include <sstream>
#include <ostream>
#include <string_view>

#include <fmt/format.h>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/error.hpp"
#include "csv_line.hpp"

namespace binnacle {
namespace {

using detail::csv_field;
using detail::csv_split;
using detail::csv_trim;
using detail::read_csv_lines;

std::string shown(std::string_view s) {
    if (s.size() > 40) return fmt::format("\"{}...\"", s.substr(0, 40));
    return fmt::format("\"{}\"", s);
}

double parse_ratio(std::string_view text) {
    double v = 0;
    const char* end = text.data() + text.size();
    auto [p, ec] = std::from_chars(text.data(), end, v);
    if (ec != std::errc() || p != end)
        throw InputError(fmt::format("{} is not a number (H_k/H is a ratio such as 0.97)", shown(text)));
    if (!std::isfinite(v)) throw InputError(fmt::format("{} is not a finite number", shown(text)));
    if (v <= 0.0) throw InputError(fmt::format("{} is not positive: H_k/H is a ratio of two field strengths", shown(text)));
    if (v > 10.0) throw InputError(fmt::format("{} is not a plausible H_k/H (more than 10)", shown(text)));
    return v;
}

double parse_standard_error(std::string_view text) {
    double v = 0;
    const char* end = text.data() + text.size();
    auto [p, ec] = std::from_chars(text.data(), end, v);
    if (ec != std::errc() || p != end)
        throw InputError(fmt::format("{} is not a number (the standard error of δ in degrees, such as 0.5)", shown(text)));
    if (!std::isfinite(v)) throw InputError(fmt::format("{} is not a finite number", shown(text)));
    if (v <= 0.0) throw InputError(fmt::format("{} is not positive: a standard error is greater than 0", shown(text)));
    if (v > 30.0) throw InputError(fmt::format("{} is not a plausible standard error of a deviation (more than 30°)", shown(text)));
    return v;
}

enum class Column { compass_course, deviation, hk_ratio, note, source, m_deviation };
constexpr const char* column_names[] = {"compass_course", "deviation", "hk_ratio", "note", "source", "m_deviation"};

}  // namespace

std::vector<Observation> read_swing_csv(std::istream& in, const std::string& source) {
    std::vector<Observation> out;
    std::vector<Column> columns;
    const detail::CsvLimits limits{swing_csv_max_line, swing_csv_max_rows, "a swing file", "observations"};
    const bool header_seen = read_csv_lines(in, source, limits, [&](long line_no, std::vector<std::string>& fields) {
        bool has_kk = false, has_dev = false;
        for (const auto& f : fields) {
            std::string name = f;
            std::transform(name.begin(), name.end(), name.begin(), [](unsigned char ch) { return std::tolower(ch); });
            Column col;
            if (name == "compass_course") col = Column::compass_course, has_kk = true;
            else if (name == "deviation") col = Column::deviation, has_dev = true;
            else if (name == "hk_ratio") col = Column::hk_ratio;
            else if (name == "note") col = Column::note;
            else if (name == "source") col = Column::source;
            else if (name == "m_deviation") col = Column::m_deviation;
            else if (!name.empty() && (std::isdigit(static_cast<unsigned char>(name[0])) || name[0] == '-'))
                throw InputError("the first line must be the header compass_course,deviation[,hk_ratio]; "
                                 "it starts with a number",
                                 source, line_no);
            else
                throw InputError(fmt::format("unknown column {} (known: compass_course, deviation, hk_ratio, m_deviation, source, note)",
                                             shown(f)),
                                 source, line_no);
            if (std::find(columns.begin(), columns.end(), col) != columns.end())
                throw InputError(fmt::format("column {} appears twice", shown(f)), source, line_no);
            columns.push_back(col);
        }
        if (!has_kk || !has_dev)
            throw InputError(fmt::format("the header must name the columns compass_course and deviation "
                                         "(missing: {})",
                                         !has_kk ? "compass_course" : "deviation"),
                             source, line_no);
    }, [&](long line_no, std::vector<std::string>& fields) {
        Observation o;
        o.line = line_no;
        for (std::size_t i = 0; i < fields.size(); ++i) {
            const std::string_view f = fields[i];
            try {
                switch (columns[i]) {
                    case Column::compass_course:
                        if (f.empty()) throw InputError("empty: every observation needs its compass course");
                        o.compass_course_deg = Course::parse(f).degrees();
                        break;
                    case Column::deviation:
                        if (f.empty()) throw InputError("empty: every observation needs its deviation");
                        o.deviation_deg = Correction::parse(f).degrees();
                        break;
                    case Column::hk_ratio:
                        if (!f.empty()) {
                            o.hk_ratio = parse_ratio(f);
                            o.has_hk_ratio = true;
                        }
                        break;
                    case Column::note:
                        o.note = std::string(f);
                        break;
                    case Column::source:
                        o.source = std::string(f);
                        break;
                    case Column::m_deviation:
                        if (!f.empty()) {
                            o.m_deviation_deg = parse_standard_error(f);
                            o.has_m_deviation = true;
                        }
                        break;
                }
            } catch (const InputError& e) {
                throw e.with_context(source, line_no, column_names[static_cast<int>(columns[i])]);
            }
        }
        out.push_back(o);
    });
    if (!header_seen) throw InputError("empty input: expected the header compass_course,deviation[,hk_ratio]", source);
    if (out.empty()) throw InputError("no observations after the header", source);
    return out;
}


namespace {
/// The columns write_swing_csv uses for these observations, in its order.
std::vector<Column> columns_for(const std::vector<Observation>& obs) {
    std::vector<Column> cols{Column::compass_course, Column::deviation};
    auto any = [&](auto pred) { return std::any_of(obs.begin(), obs.end(), pred); };
    if (any([](const Observation& o) { return o.has_hk_ratio; })) cols.push_back(Column::hk_ratio);
    if (any([](const Observation& o) { return o.has_m_deviation; })) cols.push_back(Column::m_deviation);
    if (any([](const Observation& o) { return !o.source.empty(); })) cols.push_back(Column::source);
    if (any([](const Observation& o) { return !o.note.empty(); })) cols.push_back(Column::note);
    return cols;
}

std::string field_text(const Observation& o, Column c) {
    switch (c) {
        case Column::compass_course: return exact_decimal(o.compass_course_deg);
        case Column::deviation: return exact_decimal(o.deviation_deg);
        case Column::hk_ratio: return o.has_hk_ratio ? exact_decimal(o.hk_ratio) : std::string();
        case Column::m_deviation: return o.has_m_deviation ? exact_decimal(o.m_deviation_deg) : std::string();
        case Column::source: return csv_field(o.source);
        case Column::note: return csv_field(o.note);
    }
    return {};
}

std::string row_text(const Observation& o, const std::vector<Column>& cols) {
    std::string line;
    for (std::size_t i = 0; i < cols.size(); ++i) {
        if (i) line += ',';
        line += field_text(o, cols[i]);
    }
    return line;
}

std::string header_text(const std::vector<Column>& cols) {
    std::string line;
    for (std::size_t i = 0; i < cols.size(); ++i) {
        if (i) line += ',';
        line += column_names[static_cast<int>(cols[i])];
    }
    return line;
}
}  // namespace

void write_swing_csv(std::ostream& out, const std::vector<Observation>& obs) {
    const std::vector<Column> cols = columns_for(obs);
    // Every line first, so that nothing is written when one would be longer than the reader takes (a
    // note's quotes are doubled: a note the reader took can come out too long).
    std::vector<std::string> rows;
    rows.reserve(obs.size());
    for (std::size_t i = 0; i < obs.size(); ++i) {
        rows.push_back(row_text(obs[i], cols));
        if (rows.back().size() > swing_csv_max_line)
            throw InputError(fmt::format("observation {}'s line would be longer than {} bytes (its note or source, "
                                         "quoted): the file could not be read back",
                                         i + 1, swing_csv_max_line));
    }
    out << header_text(cols) << '\n';
    for (const auto& r : rows) out << r << '\n';
}

std::string swing_csv_header(const Observation& o) { return header_text(columns_for({o})); }
std::string swing_csv_row(const Observation& o) { return row_text(o, columns_for({o})); }

std::string append_to_swing_csv(const std::string& existing, const Observation& o, const std::string& source) {
    const std::vector<Column> wanted = columns_for({o});
    if (existing.find_first_not_of(" \t\r\n") == std::string::npos)
        return header_text(wanted) + "\n" + row_text(o, wanted) + "\n";
    {
        std::istringstream in(existing);
        (void)read_swing_csv(in, source);  // refuses a damaged file before anything is changed
    }
    // Find the header line (the first line that is not blank or a comment) and its columns.
    const bool crlf = existing.find("\r\n") != std::string::npos;
    const std::string eol = crlf ? "\r\n" : "\n";
    std::vector<std::string> lines;
    {
        std::size_t pos = 0;
        while (pos < existing.size()) {
            const std::size_t nl = existing.find('\n', pos);
            const std::size_t end = nl == std::string::npos ? existing.size() : nl;
            std::string l = existing.substr(pos, end - pos);
            if (!l.empty() && l.back() == '\r') l.pop_back();
            lines.push_back(std::move(l));
            pos = nl == std::string::npos ? existing.size() : nl + 1;
        }
    }
    std::vector<Column> cols;
    std::size_t header_index = 0;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        std::string_view l = lines[i];
        if (i == 0 && l.substr(0, 3) == "\xEF\xBB\xBF") l.remove_prefix(3);
        const std::string_view bare = csv_trim(l);
        if (bare.empty() || bare.front() == '#') continue;
        header_index = i;
        for (const auto& f : csv_split(l)) {
            std::string name = f;
            std::transform(name.begin(), name.end(), name.begin(), [](unsigned char ch) { return std::tolower(ch); });
            for (int c = 0; c < 6; ++c)
                if (name == column_names[c]) cols.push_back(static_cast<Column>(c));
        }
        break;
    }
    // Columns the observation needs that the file lacks are added at the end of the header, and an empty
    // field is added to every earlier observation: nothing of the file is lost or reordered.
    std::vector<Column> added;
    for (Column c : wanted)
        if (std::find(cols.begin(), cols.end(), c) == cols.end()) added.push_back(c);
    std::string out;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        std::string l = lines[i];
        const std::string_view bare = csv_trim(l);
        const bool data = i > header_index && !bare.empty() && bare.front() != '#';
        if (i == header_index)
            for (Column c : added) l += std::string(",") + column_names[static_cast<int>(c)];
        else if (data)
            l += std::string(added.size(), ',');
        if (i + 1 == lines.size() && l.empty()) break;  // the file's final newline
        out += l + eol;
    }
    cols.insert(cols.end(), added.begin(), added.end());
    if (row_text(o, cols).size() > swing_csv_max_line)
        throw InputError(fmt::format("the observation's line would be longer than {} bytes", swing_csv_max_line),
                         source);
    out += row_text(o, cols) + eol;
    return out;
}

}  // namespace binnacle
