#pragma once
// error_text(): the message of the reel::Error a piece of code throws, for tests that check
// what a user would read. Many tests in every folder need exactly this; one copy keeps them
// agreeing on what counts as "the expected failure".

#include <gtest/gtest.h>

#include <exception>
#include <functional>
#include <string>

#include "kernels/host/error.h"

namespace reel::test {

// Runs f and returns the what() of the reel::Error it throws. A caller expects f to reject its
// input with a user-facing message, so anything else fails the test where it happened:
//  - nothing thrown: a gtest failure and "" (which no expected message equals);
//  - an InternalError (a reel bug, not bad input): a failure and the message prefixed
//    "internal: ", so it can never pass for the user-facing text;
//  - any other exception: a failure and "".
// The failure names the caller's file and line, not this header's. (__builtin_FILE/LINE as
// default arguments rather than std::source_location: clang 14, the sanitizer build's
// compiler, cannot compile libstdc++ 12's <source_location>.)
// Tests that also check Error::loc() or an exception subtype keep their own try/catch.
inline std::string error_text(const std::function<void()>& f, const char* file = __builtin_FILE(),
                              int line = __builtin_LINE()) {
    try {
        f();
    } catch (const InternalError& e) {
        ADD_FAILURE_AT(file, line) << "internal error instead of a user-facing one: " << e.what();
        return std::string("internal: ") + e.what();
    } catch (const Error& e) {
        return e.what();
    } catch (const std::exception& e) {
        ADD_FAILURE_AT(file, line) << "not a reel::Error: " << e.what();
        return "";
    } catch (...) {
        ADD_FAILURE_AT(file, line) << "threw something not a std::exception";
        return "";
    }
    ADD_FAILURE_AT(file, line) << "no error thrown";
    return "";
}

}  // namespace reel::test
