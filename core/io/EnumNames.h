#pragma once
// EnumNames — the one way an enum is named where the CLI, the project file and the packs spell it: a table of
// {value, name} per enum, and the lookups both ways. An unknown name is refused with one message shape,
//
//     <what> "<name>": unknown; use a, b or c
//
// so every option and every stored field says the same thing about a misspelt value.
#include "core/Error.h"

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace coart {

template <typename E>
struct EnumName {
    E value;
    const char* name;
};

template <typename E, std::size_t N>
using EnumNames = std::array<EnumName<E>, N>;

/// The name of `value`; a value missing from the table is a programming error (coart::Error).
template <typename E, std::size_t N>
const char* enumName(const EnumNames<E, N>& names, E value)
{
    for (const auto& n : names)
        if (n.value == value)
            return n.name;
    throw Error("enum value without a name in its table");
}

/// The value named `name`, or nothing.
template <typename E, std::size_t N>
std::optional<E> findEnum(const EnumNames<E, N>& names, std::string_view name)
{
    for (const auto& n : names)
        if (name == n.name)
            return n.value;
    return std::nullopt;
}

/// "a, b or c": the table's names, for messages.
template <typename E, std::size_t N>
std::string enumChoices(const EnumNames<E, N>& names)
{
    std::string out;
    for (std::size_t i = 0; i < N; ++i)
        out += (i == 0 ? "" : i + 1 == N ? " or " : ", ") + std::string(names[i].name);
    return out;
}

/// The value named `name`; throws coart::Error `<what> "<name>": unknown; use …` otherwise.
template <typename E, std::size_t N>
E enumFromName(const EnumNames<E, N>& names, std::string_view name, std::string_view what)
{
    if (const auto v = findEnum(names, name))
        return *v;
    throw Error(std::string(what) + " \"" + std::string(name) + "\": unknown; use " + enumChoices(names));
}

} // namespace coart
