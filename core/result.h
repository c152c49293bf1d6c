// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "error.h"

#include <optional>
#include <type_traits>
#include <utility>
#include <variant>

namespace loco {

// What every fallible core function returns: its value, or why there is
// none (docs/architecture.md, "Errors"). E is Error unless the problem has
// another kind of place: Errors (every problem of a file, in file order),
// RequestError (a key of a request), ...
//
//     Result<Gait> gait = loadGaitFile(path);
//     if (!gait)
//         return gait.error();
//     use(*gait);
//
// A function returns a value or an E and both convert implicitly, so
// `return Error{...};` and `return gait;` read as they mean.
template <typename T, typename E = Error>
class [[nodiscard]] Result
{
    static_assert(!std::is_same_v<std::decay_t<T>, std::decay_t<E>>, "a Result's value and error types must differ");

public:
    using value_type = T;
    using error_type = E;

    Result(T value) : m_state(std::in_place_index<0>, std::move(value)) {}
    Result(E error) : m_state(std::in_place_index<1>, std::move(error)) {}
    // A value of a type that converts to T (a derived class, a string literal for std::string, ...).
    template <typename U>
        requires(std::is_constructible_v<T, U &&> && !std::is_same_v<std::decay_t<U>, T>
                 && !std::is_same_v<std::decay_t<U>, E> && !std::is_convertible_v<U &&, E>)
    Result(U &&value) : m_state(std::in_place_index<0>, std::forward<U>(value))
    {
    }

    bool ok() const { return m_state.index() == 0; }
    explicit operator bool() const { return ok(); }

    // The value; only when ok().
    T &value() & { return std::get<0>(m_state); }
    const T &value() const & { return std::get<0>(m_state); }
    T &&value() && { return std::get<0>(std::move(m_state)); }
    T &operator*() & { return value(); }
    const T &operator*() const & { return value(); }
    T &&operator*() && { return std::move(*this).value(); }
    T *operator->() { return &value(); }
    const T *operator->() const { return &value(); }

    // The value, or `fallback` when there is none.
    T valueOr(T fallback) const & { return ok() ? value() : std::move(fallback); }

    // Why there is no value; only when !ok().
    const E &error() const & { return std::get<1>(m_state); }
    E &&error() && { return std::get<1>(std::move(m_state)); }

    // The value as an optional, for code that only asks whether there is one.
    std::optional<T> toOptional() && { return ok() ? std::optional<T>(std::move(*this).value()) : std::nullopt; }

private:
    std::variant<T, E> m_state;
};

// A fallible step that gives nothing back but success: Result<void> is
// ok() when default-made, and holds an E otherwise.
template <typename E>
class [[nodiscard]] Result<void, E>
{
public:
    using value_type = void;
    using error_type = E;

    Result() = default;
    Result(E error) : m_error(std::move(error)) {}

    bool ok() const { return !m_error.has_value(); }
    explicit operator bool() const { return ok(); }

    const E &error() const & { return *m_error; }
    E &&error() && { return std::move(*m_error); }

private:
    std::optional<E> m_error;
};

// The success of a Result<void>, where `return {};` would not say it.
inline Result<void> success()
{
    return {};
}

} // namespace loco
