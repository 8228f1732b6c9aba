// The libFuzzer entry of one fuzz target: compiled once for each, with BINNACLE_FUZZ_ENTRY=fuzz_NAME
// (fuzz/CMakeLists.txt). An exception the target lets escape ends in std::terminate: libFuzzer reports the
// crash and saves the input.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_target.hpp"

#ifndef BINNACLE_FUZZ_ENTRY
#error "BINNACLE_FUZZ_ENTRY (the target's function, fuzz_NAME) must be defined by the build"
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    binnacle::fuzz::BINNACLE_FUZZ_ENTRY(std::string_view(reinterpret_cast<const char*>(data), size));
    return 0;
}
