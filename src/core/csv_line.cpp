#include "csv_line.hpp"

#include "binnacle/core/error.hpp"

namespace binnacle::detail {

std::string_view csv_trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
    if (s.size() >= 2 && s.front() == '"' && s.back() == '"') s = s.substr(1, s.size() - 2);
    return s;
}

std::vector<std::string> csv_split(std::string_view line) {
    std::vector<std::string> out;
    std::size_t i = 0;
    for (;;) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
        std::string field;
        if (i < line.size() && line[i] == '"') {
            ++i;
            for (;;) {
                if (i >= line.size()) throw InputError("a quoted field is not closed");
                if (line[i] == '"') {
                    if (i + 1 < line.size() && line[i + 1] == '"') {
                        field += '"';
                        i += 2;
                        continue;
                    }
                    ++i;
                    break;
                }
                field += line[i++];
            }
            while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
            if (i < line.size() && line[i] != ',') throw InputError("text after a closing quote");
        } else {
            const std::size_t comma = line.find(',', i);
            field = std::string(csv_trim(line.substr(i, comma == std::string_view::npos ? std::string_view::npos : comma - i)));
            i = comma == std::string_view::npos ? line.size() : comma;
        }
        out.push_back(std::move(field));
        if (i >= line.size()) break;
        ++i;  // the comma
    }
    return out;
}

std::string csv_field(const std::string& f) {
    const auto blank = [](char c) { return c == ' ' || c == '\t'; };
    if (f.find_first_of(",\"\r") == std::string::npos && (f.empty() || (!blank(f.front()) && !blank(f.back()))))
        return f;
    std::string q = "\"";
    for (char c : f) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

}  // namespace binnacle::detail

#include <optional>

#include <fmt/format.h>

namespace binnacle::detail {

bool read_csv_lines(std::istream& in, const std::string& source, const CsvLimits& limits,
                    const std::function<void(long, std::vector<std::string>&)>& header,
                    const std::function<void(long, std::vector<std::string>&)>& row) {
    const std::size_t max_line = limits.max_line;
    std::string buf(max_line + 2, '\0');
    long line_no = 0;
    std::optional<std::size_t> columns;
    std::size_t rows = 0;
    for (;;) {
        in.getline(buf.data(), static_cast<std::streamsize>(buf.size()));
        const auto got = static_cast<std::size_t>(in.gcount());
        if (in.bad()) throw InputError("read error", source, line_no + 1);
        if (got == 0 && in.eof()) break;
        ++line_no;
        if (in.fail() && !in.eof())
            throw InputError(fmt::format("line longer than {} bytes: this is not {}", max_line, limits.what), source,
                             line_no);
        std::string_view line(buf.data(), got > 0 && !in.eof() ? got - 1 : got);  // without the '\n'
        if (line.size() > max_line)
            throw InputError(fmt::format("line longer than {} bytes: this is not {}", max_line, limits.what), source,
                             line_no);
        if (line.find('\0') != std::string_view::npos)
            throw InputError("NUL byte in the line: this is not a text file", source, line_no);
        if (line_no == 1 && line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        const std::string_view bare = csv_trim(line);
        const bool last = in.eof();
        if (!bare.empty() && bare.front() != '#') {
            std::vector<std::string> fields;
            try {
                fields = csv_split(line);
            } catch (const InputError& e) {
                throw e.with_context(source, line_no, "");
            }
            if (!columns) {
                header(line_no, fields);
                columns = fields.size();
            } else {
                if (fields.size() != *columns)
                    throw InputError(fmt::format("{} field{} where the header has {}", fields.size(),
                                                 fields.size() == 1 ? "" : "s", *columns),
                                     source, line_no);
                if (rows >= limits.max_rows)
                    throw InputError(fmt::format("more than {} {}: this is not a swing", limits.max_rows, limits.rows),
                                     source, line_no);
                ++rows;
                row(line_no, fields);
            }
        }
        if (last) break;
    }
    return columns.has_value();
}

}  // namespace binnacle::detail
