#pragma once
// Reading fields of untrusted JSON (manifests, stored documents) with errors that say where: "<where>: missing
// \"key\"", "<where>: \"key\" has the wrong type", "<where>: \"key\" must be a non-empty array", "<where>: \"key\" must
// be an integer in [lo, hi]".
#include "core/Error.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace coart {

/// `v` as an integer in [lo, hi]. nlohmann's get<int>() casts whatever integer the text held, so 4294967312 read
/// as 16; this refuses a non-integer and an integer out of range alike: "<where>: \"field\" must be an integer
/// in [lo, hi]" (`field` names the key, or the key and the element: "canvas[0]").
inline int jsonInt(const nlohmann::json& v, int lo, int hi, const std::string& where, const std::string& field)
{
    bool integer = false;
    long long n = 0;
    if (v.is_number_unsigned()) { // beyond int64 too: compared before any cast
        const std::uint64_t u = v.get<std::uint64_t>();
        integer = u <= static_cast<std::uint64_t>(std::numeric_limits<int>::max());
        n = integer ? static_cast<long long>(u) : 0;
    } else if (v.is_number_integer()) {
        n = v.get<std::int64_t>();
        integer = true;
    }
    if (!integer || n < lo || n > hi)
        throw Error(where + ": \"" + field + "\" must be an integer in [" + std::to_string(lo) + ", " +
                    std::to_string(hi) + "]");
    return static_cast<int>(n);
}

/// The same for a field of any int value ([INT_MIN, INT_MAX]).
inline int jsonInt(const nlohmann::json& v, const std::string& where, const std::string& field)
{
    return jsonInt(v, std::numeric_limits<int>::min(), std::numeric_limits<int>::max(), where, field);
}

/// Whether `j` is an object whose `key` is the string `expected` (a file's "format" tag). nlohmann's
/// `value(key, "")` threw its type_error for a tag of another type (`"format": 0`) instead of answering no, and
/// that escaped the readers' errors (found by `make fuzz`). Any nlohmann JSON type (the OSC mapping's is ordered).
template <class Json> bool jsonTagIs(const Json& j, const char* key, const std::string& expected)
{
    return j.is_object() && j.contains(key) && j.at(key).is_string() &&
           j.at(key).template get_ref<const typename Json::string_t&>() == expected;
}

template <class T> T jsonField(const nlohmann::json& j, const char* key, const std::string& where)
{
    if (!j.is_object() || !j.contains(key))
        throw Error(where + ": missing \"" + key + "\"");
    try {
        return j.at(key).get<T>();
    } catch (const nlohmann::json::exception&) {
        throw Error(where + ": \"" + key + "\" has the wrong type");
    }
}

/// An int field goes through jsonInt: a value beyond int is refused, not wrapped (the primary template's get<int>()
/// would wrap it), as is a number that is not an integer.
template <> inline int jsonField<int>(const nlohmann::json& j, const char* key, const std::string& where)
{
    if (!j.is_object() || !j.contains(key))
        throw Error(where + ": missing \"" + key + "\"");
    return jsonInt(j.at(key), where, key);
}

/// The same for an array of ints; an element is named "key[i]".
template <>
inline std::vector<int> jsonField<std::vector<int>>(const nlohmann::json& j, const char* key, const std::string& where)
{
    if (!j.is_object() || !j.contains(key))
        throw Error(where + ": missing \"" + key + "\"");
    if (!j.at(key).is_array())
        throw Error(where + ": \"" + key + "\" has the wrong type");
    std::vector<int> out;
    for (std::size_t i = 0; i < j.at(key).size(); ++i)
        out.push_back(jsonInt(j.at(key)[i], where, std::string(key) + "[" + std::to_string(i) + "]"));
    return out;
}

/// The array `key` of `j`; `nonEmpty` also refuses an empty one.
inline const nlohmann::json& jsonArray(const nlohmann::json& j, const char* key, const std::string& where,
                                       bool nonEmpty = true)
{
    if (!j.is_object() || !j.contains(key) || !j.at(key).is_array() || (nonEmpty && j.at(key).empty()))
        throw Error(where + ": \"" + key + "\" must be " + (nonEmpty ? "a non-empty array" : "an array"));
    return j.at(key);
}

/// An optional field: `fallback` when `key` is absent, else jsonField<T> (a value of the wrong type is refused with
/// where and the key, where nlohmann's `value(key, fallback)` threw its own type_error).
template <class T> T jsonOptional(const nlohmann::json& j, const char* key, const T& fallback, const std::string& where)
{
    return j.is_object() && j.contains(key) ? jsonField<T>(j, key, where) : fallback;
}

} // namespace coart
