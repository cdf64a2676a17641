// support/expect_error.hpp: asserting that code throws the sg::Error we mean.
//
//     EXPECT_TRUE(sg::test::throwsError([&] { readPng("x"); }, sg::ErrorCode::IoError,
//                                       "readPng(): cannot open 'x': No such file or directory"));
//
// Checks the code and the whole message, so that a test fails when a message loses the function
// that raised it or the value it names ("Class::method(): what went wrong"). Only a message that
// ends in text from outside the project, a GL driver's compile log, is checked up to where that
// text starts, by throwsErrorStartingWith().
#pragma once

#include <gtest/gtest.h>

#include <exception>
#include <string>
#include <string_view>
#include <utility>

#include "sg/core/error.hpp"

namespace sg::test {

enum class MessageMatch { Whole, Start };

template <typename F>
::testing::AssertionResult throwsErrorMatching(F&& f, ErrorCode code, std::string_view expected,
                                               MessageMatch match) {
    try {
        f();
    } catch (const Error& e) {
        const std::string message = e.what();
        if (e.code() != code) {
            return ::testing::AssertionFailure()
                   << "threw " << errorCodeName(e.code()) << " instead of " << errorCodeName(code)
                   << ": " << message;
        }
        const bool matches =
            match == MessageMatch::Whole ? message == expected : message.starts_with(expected);
        if (!matches) {
            return ::testing::AssertionFailure()
                   << "message \"" << message << "\"\n"
                   << (match == MessageMatch::Whole ? "expected \"" : "expected a start \"")
                   << expected << "\"";
        }
        return ::testing::AssertionSuccess() << message;
    } catch (const std::exception& e) {
        return ::testing::AssertionFailure() << "threw a non-sg exception: " << e.what();
    }
    return ::testing::AssertionFailure() << "did not throw";
}

template <typename F>
::testing::AssertionResult throwsError(F&& f, ErrorCode code, std::string_view message) {
    return throwsErrorMatching(std::forward<F>(f), code, message, MessageMatch::Whole);
}

template <typename F>
::testing::AssertionResult throwsErrorStartingWith(F&& f, ErrorCode code, std::string_view start) {
    return throwsErrorMatching(std::forward<F>(f), code, start, MessageMatch::Start);
}

}  // namespace sg::test
