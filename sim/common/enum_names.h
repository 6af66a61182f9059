#pragma once
// One name table per enum, `{value, "name"}` in declaration order: the same table parses the
// scenario's text (ParseEnum) and names the value everywhere else (EnumNameOf), so the two
// cannot drift. Header-only and free of YAML, so any part of sim/ may use it.

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace jointsim::sim {

template <typename Enum>
struct EnumName {
  Enum value;
  std::string_view name;
};

/// The name of value in table ("?" for a value the table does not list).
template <typename Enum, size_t N>
constexpr std::string_view EnumNameOf(const std::array<EnumName<Enum>, N>& table, Enum value) {
  for (const auto& entry : table) {
    if (entry.value == value) return entry.name;
  }
  return "?";
}

/// The value named name in table, or nullopt.
template <typename Enum, size_t N>
constexpr std::optional<Enum> ParseEnum(const std::array<EnumName<Enum>, N>& table,
                                        std::string_view name) {
  for (const auto& entry : table) {
    if (entry.name == name) return entry.value;
  }
  return std::nullopt;
}

/// The table's names in order ("allowed: a, b" in messages and docs).
template <typename Enum, size_t N>
std::vector<std::string> EnumNames(const std::array<EnumName<Enum>, N>& table) {
  std::vector<std::string> names;
  names.reserve(N);
  for (const auto& entry : table) names.emplace_back(entry.name);
  return names;
}

}  // namespace jointsim::sim
