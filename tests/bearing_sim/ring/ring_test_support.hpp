#pragma once
/// Test code shared by the outer-ring suites (test_ring_fe, test_cms).

#include "common/core/error.hpp"

#include <gtest/gtest.h>
#include <string>

namespace bearing::test {

/// Expects `f` to throw common::Error whose message contains `needle`.
template <class F>
void expect_error(F&& f, const std::string& needle) {
    try {
        f();
        ADD_FAILURE() << "no common::Error thrown (expected '" << needle << "')";
    } catch (const common::Error& e) {
        EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
}

} // namespace bearing::test
