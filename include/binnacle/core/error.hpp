// binnacle/core/error.hpp -- the one exception type for bad input.
//
// Every reader of user input (a number typed on the command line, a CSV field, a JSON key) reports a
// problem as an InputError whose message names the input, the line, the field and the reason, e.g.
//   swing.csv:7: field 'deviation': "3.5X" is not a deviation (expected e.g. 3.5, -2, 3.5E, 2W, 3°30'E)
// The CLI turns an InputError into that one line on stderr and exit status 2. The reason, the source and the
// field are kept (and shown) through quote_input() (core/text.hpp): input quoted in a message can never put
// a control character, a bidirectional control or a byte that is not UTF-8 on the user's screen.
#pragma once

#include <stdexcept>
#include <string>

namespace binnacle {

class InputError : public std::runtime_error {
public:
    /// @param reason what is wrong, in words a navigator understands. Each text is stored escaped by
    ///        quote_input(), and the accessors return it so.
    /// @param source the input's name (file name, "-" / "stdin", "--coefficients"); may be empty.
    /// @param line 1-based line number, 0 when the input has no lines.
    /// @param field the field or key, may be empty.
    explicit InputError(std::string reason, std::string source = {}, long line = 0, std::string field = {});

    const std::string& reason() const noexcept { return reason_; }
    const std::string& source() const noexcept { return source_; }
    long line() const noexcept { return line_; }
    const std::string& field() const noexcept { return field_; }

    /// The same error with context added where it was still missing (used by readers that call the
    /// context-free parsers).
    InputError with_context(const std::string& source, long line, const std::string& field) const;

private:
    std::string reason_;
    std::string source_;
    long line_;
    std::string field_;
};

/// A physically impossible request on a valid model, e.g. a compass course this ship can never show.
class DomainError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace binnacle
