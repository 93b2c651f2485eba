// Counters that describe their fields once. A counters struct lists its
// members with their names in one table,
//
//   struct UdpCounters {
//     uint64_t sent = 0, delivered = 0;
//     static constexpr std::array<CounterField<UdpCounters>, 2> kFields{{
//         {"sent", &UdpCounters::sent}, {"delivered", &UdpCounters::delivered}}};
//   };
//
// and summing (totals over nodes), the results database's node_stats rows and
// the documentation's counter tables all walk that table. A struct may also
// hold drop counts by reason: `std::array<uint64_t, N> drops` indexed by an
// enum `DropReason` that has EnumNames; those appear as "drop_<reason>".
// CountersCovered<C>() is true when the table and the drops array account for
// every byte of C, so a member added without a name fails a static_assert.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "swarmnet/core/enum-names.h"

namespace swarmnet {

template <class C>
struct CounterField {
  std::string_view name;
  uint64_t C::*member;
};

template <class C>
concept DescribedCounters = requires {
  C::kFields;
};

template <class C>
concept HasDropReasons = requires(const C& c) {
  typename C::DropReason;
  c.drops;
};

template <DescribedCounters C>
constexpr bool CountersCovered() {
  size_t n = C::kFields.size();
  if constexpr (HasDropReasons<C>) n += std::tuple_size_v<decltype(C{}.drops)>;
  return n * sizeof(uint64_t) == sizeof(C);
}

// into += from, field by field.
template <DescribedCounters C>
void AddCounters(C& into, const C& from) {
  for (const auto& f : C::kFields) into.*(f.member) += from.*(f.member);
  if constexpr (HasDropReasons<C>) {
    for (size_t i = 0; i < into.drops.size(); ++i) into.drops[i] += from.drops[i];
  }
}

// fn(name, value) for every field in table order, then every drop reason in
// the reason enum's table order as "drop_<reason>".
template <DescribedCounters C, class Fn>
void ForEachCounter(const C& c, Fn&& fn) {
  for (const auto& f : C::kFields) fn(f.name, c.*(f.member));
  if constexpr (HasDropReasons<C>) {
    using R = typename C::DropReason;
    for (const auto& e : EnumNames<R>::kTable) {
      fn(std::string("drop_").append(e.name), c.drops[static_cast<size_t>(e.value)]);
    }
  }
}

}  // namespace swarmnet
