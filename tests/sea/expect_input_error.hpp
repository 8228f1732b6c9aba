// Test support for the observation sources: expect an InputError naming a field.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "binnacle/core/error.hpp"

namespace binnacle::testing {

/// The InputError thrown by `f`, or a test failure.
inline std::optional<InputError> input_error(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e;
    } catch (const std::exception& e) {
        ADD_FAILURE() << "not an InputError: " << e.what();
        return std::nullopt;
    }
    ADD_FAILURE() << "no exception";
    return std::nullopt;
}

/// `f` throws an InputError naming `field`, with `in_message` in its message when given.
inline void expect_field(const std::function<void()>& f, const std::string& field, const std::string& in_message = {}) {
    const auto e = input_error(f);
    ASSERT_TRUE(e.has_value());
    EXPECT_EQ(e->field(), field) << e->what();
    if (!in_message.empty()) {
        EXPECT_NE(std::string(e->what()).find(in_message), std::string::npos) << e->what();
    }
}

}  // namespace binnacle::testing
