#include "binnacle/core/error.hpp"

#include <fmt/format.h>

#include "binnacle/core/text.hpp"

namespace binnacle {
namespace {
std::string compose(const std::string& reason, const std::string& source, long line, const std::string& field) {
    std::string out;
    if (!source.empty()) out += source;
    if (line > 0) out += fmt::format("{}{}", out.empty() ? "line " : ":", line);
    if (!out.empty()) out += ": ";
    if (!field.empty()) out += fmt::format("field '{}': ", field);
    out += reason;
    return out;
}
}  // namespace

InputError::InputError(std::string reason, std::string source, long line, std::string field)
    : std::runtime_error(compose(quote_input(reason), quote_input(source), line, quote_input(field))),
      reason_(quote_input(reason)),
      source_(quote_input(source)),
      line_(line),
      field_(quote_input(field)) {}

InputError InputError::with_context(const std::string& source, long line, const std::string& field) const {
    return InputError(reason_, source_.empty() ? source : source_, line_ > 0 ? line_ : line,
                      field_.empty() ? field : field_);
}

}  // namespace binnacle
