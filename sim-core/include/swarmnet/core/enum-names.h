// One table per enum: the names an enum's values have in files, on the
// command line, in the results database and in messages. An enum joins by
// specialising EnumNames next to its declaration:
//
//   template <> struct EnumNames<Standard> {
//     static constexpr std::array<EnumName<Standard>, 2> kTable{{
//         {Standard::k80211a, "80211a"}, {Standard::k80211b, "80211b"}}};
//   };
//
// and then ToString, ParseEnum and EnumChoices all read that one table, so a
// name cannot be spelled two ways in two places.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace swarmnet {

template <class E>
struct EnumName {
  E value;
  std::string_view name;
};

template <class E>
struct EnumNames;  // specialised once per enum, beside the enum

template <class E>
concept NamedEnum = requires {
  EnumNames<E>::kTable;
};

// The table's name for `v` ("?" for a value the table lacks).
template <NamedEnum E>
constexpr std::string_view EnumToString(E v) {
  for (const auto& e : EnumNames<E>::kTable)
    if (e.value == v) return e.name;
  return "?";
}

template <NamedEnum E>
constexpr std::optional<E> ParseEnum(std::string_view name) {
  for (const auto& e : EnumNames<E>::kTable)
    if (e.name == name) return e.value;
  return std::nullopt;
}

// Every name, in table order (for --help, CLI choices and error messages).
template <NamedEnum E>
std::vector<std::string> EnumChoices() {
  std::vector<std::string> out;
  for (const auto& e : EnumNames<E>::kTable) out.emplace_back(e.name);
  return out;
}

// "a, b or c": the allowed values, for an error message.
template <NamedEnum E>
std::string EnumChoiceList() {
  std::string out;
  const auto& t = EnumNames<E>::kTable;
  for (size_t i = 0; i < t.size(); ++i) {
    if (i > 0) out += i + 1 == t.size() ? " or " : ", ";
    out += t[i].name;
  }
  return out;
}

}  // namespace swarmnet
