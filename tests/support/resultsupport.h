// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Reading a Result (core/result.h) in a test's expectations (GoogleTest).
#include "result.h"

#include <gtest/gtest.h>

#include <string>

namespace loco::testsupport {

// The error text of a Result that should have succeeded, for a failure message.
template<typename R>
std::string whyNot(const R &result)
{
    if (result)
        return {};
    if constexpr (requires { result.error().toString(); })
        return result.error().toString();
    else if constexpr (requires { result.error().front().toString(); })
        return result.error().empty() ? std::string("failed") : result.error().front().toString();
    else if constexpr (requires { result.error().text(); })
        return result.error().text().toStdString();
    else
        return "failed";
}

// ASSERT_TRUE(succeeded(parse(...))) reports the error when it fails.
template<typename R>
testing::AssertionResult succeeded(const R &result)
{
    if (result)
        return testing::AssertionSuccess();
    return testing::AssertionFailure() << whyNot(result);
}

// The error of a Result that should have failed; a default E when it did
// not, so an expectation on the message fails instead of the test crashing.
template<typename R>
typename R::error_type errorOf(const R &result)
{
    return result ? typename R::error_type{} : result.error();
}

} // namespace loco::testsupport
