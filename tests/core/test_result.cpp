// SPDX-License-Identifier: GPL-3.0-or-later
// Result<T>: a value or why there is none, as every fallible core function returns.
#include "result.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>

namespace loco {
namespace {

Result<int> half(int n)
{
    if (n % 2 != 0)
        return Error{"n", 0, 0, std::to_string(n) + " is odd"};
    return n / 2;
}

struct Base
{
    virtual ~Base() = default;
};
struct Derived : Base
{
};

TEST(Result, HoldsTheValueOrTheError)
{
    const Result<int> four = half(8);
    ASSERT_TRUE(four.ok());
    EXPECT_TRUE(static_cast<bool>(four));
    EXPECT_EQ(*four, 4);
    EXPECT_EQ(four.valueOr(-1), 4);

    const Result<int> odd = half(7);
    ASSERT_FALSE(odd.ok());
    EXPECT_EQ(odd.error().toString(), "n: 7 is odd");
    EXPECT_EQ(odd.valueOr(-1), -1);
}

TEST(Result, VoidIsSuccessOrAnError)
{
    EXPECT_TRUE(success().ok());
    const Result<void> failed = Error{"f.json", 3, 4, "bad"};
    ASSERT_FALSE(failed);
    EXPECT_EQ(failed.error().toString(), "f.json:3:4: bad");
}

TEST(Result, OtherErrorTypesAndConvertingValues)
{
    const Result<std::string> text = "converted from a literal";
    EXPECT_EQ(*text, "converted from a literal");
    const Result<std::unique_ptr<Base>> base = std::make_unique<Derived>();
    ASSERT_TRUE(base);
    EXPECT_NE(dynamic_cast<const Derived *>(base->get()), nullptr);
    const Result<int, Errors> many = Errors{{"a", 1, 1, "first"}, {"a", 2, 1, "second"}};
    ASSERT_FALSE(many);
    EXPECT_EQ(many.error().size(), 2u);
}

TEST(Error, WithoutAFileItIsTheMessageAlone)
{
    EXPECT_EQ(plainError("dimension differs from 3").toString(), "dimension differs from 3");
    EXPECT_EQ((Error{"g.json", 0, 0, "bad"}).toString(), "g.json: bad");
    EXPECT_EQ((Error{"g.json", 2, 0, "bad"}).toString(), "g.json:2:1: bad");
}

} // namespace
} // namespace loco
