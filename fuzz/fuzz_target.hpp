// fuzz/fuzz_target.hpp -- what every fuzz target shares (docs/fuzzing.md).
//
// A target is a function `void fuzz_NAME(std::string_view input)` (declared below, one per fuzz_NAME.cpp). It
// hands the input to one reader of the library and checks what must hold of the answer:
//   - the reader returns a value or throws InputError (the one exception type for bad input,
//     core/error.hpp); any other exception escapes the target;
//   - what it returns is sane (finite numbers, values in their documented ranges, written forms that read
//     back to the same value), checked with BINNACLE_FUZZ_REQUIRE, which throws InvariantBroken.
// Under libFuzzer (fuzz/libfuzzer_main.cpp) an exception that escapes is a crash (std::terminate, abort),
// saved as an input to replay; in the replay test (tests/fuzz/test_fuzz_replay.cpp) it fails the test
// with its message. The same function runs in both, with and without the sanitizers.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>

#include "binnacle/core/error.hpp"

namespace binnacle::fuzz {

/// A property of an answer that must hold and does not.
class InvariantBroken : public std::logic_error {
  public:
    using std::logic_error::logic_error;
};

[[noreturn]] inline void broken(const char* what, const char* file, int line) {
    throw InvariantBroken(std::string("fuzz invariant broken at ") + file + ":" + std::to_string(line) +
                          ": " + what);
}

/// Checks a property of an answer; the message names the condition, the file and the line.
#define BINNACLE_FUZZ_REQUIRE(condition) \
    ((condition) ? static_cast<void>(0) : ::binnacle::fuzz::broken(#condition, __FILE__, __LINE__))

/// Runs `read`: true when it returned, false when it refused the input with an InputError. Every other
/// exception escapes (a bug: a reader must refuse bad input with an InputError).
template <class Read>
bool accepted(Read&& read) {
    try {
        read();
        return true;
    } catch (const InputError& e) {
        BINNACLE_FUZZ_REQUIRE(!e.reason().empty());
        return false;
    }
}

// The targets, one a file fuzz/fuzz_NAME.cpp (docs/fuzzing.md lists what each checks).
void fuzz_nmea(std::string_view input);
void fuzz_timestamps(std::string_view input);
void fuzz_swing_csv(std::string_view input);
void fuzz_ship_file(std::string_view input);
void fuzz_voyage_file(std::string_view input);
void fuzz_corrector_file(std::string_view input);
void fuzz_adjust_session(std::string_view input);
void fuzz_observation_file(std::string_view input);
void fuzz_analysis_file(std::string_view input);
void fuzz_record_import(std::string_view input);
void fuzz_workbench(std::string_view input);
void fuzz_gnss_legs(std::string_view input);
void fuzz_current_fit(std::string_view input);

}  // namespace binnacle::fuzz
