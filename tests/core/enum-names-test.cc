// One name table per enum (enum-names.h) and counters that describe their
// fields once (counter-fields.h).
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "swarmnet/core/counter-fields.h"
#include "swarmnet/core/enum-names.h"

namespace swarmnet {
namespace {

enum class Colour : uint8_t { kRed, kGreen, kBlue };

enum class Why : uint8_t { kFull, kLate };

struct TestCounters {
  uint64_t sent = 0, received = 0;
  using DropReason = Why;
  std::array<uint64_t, 2> drops{};
  static constexpr std::array<CounterField<TestCounters>, 2> kFields{
      {{"sent", &TestCounters::sent}, {"received", &TestCounters::received}}};
};

struct Uncovered {  // a member the table forgets
  uint64_t a = 0, b = 0;
  static constexpr std::array<CounterField<Uncovered>, 1> kFields{{{"a", &Uncovered::a}}};
};

}  // namespace

template <>
struct EnumNames<Colour> {
  static constexpr std::array<EnumName<Colour>, 3> kTable{
      {{Colour::kRed, "red"}, {Colour::kGreen, "green"}, {Colour::kBlue, "blue"}}};
};
template <>
struct EnumNames<Why> {
  static constexpr std::array<EnumName<Why>, 2> kTable{
      {{Why::kFull, "full"}, {Why::kLate, "late"}}};
};

namespace {

TEST(EnumNames, RoundTripsEveryValue) {
  for (const auto& e : EnumNames<Colour>::kTable) {
    EXPECT_EQ(EnumToString(e.value), e.name);
    EXPECT_EQ(ParseEnum<Colour>(e.name), e.value);
  }
  static_assert(EnumToString(Colour::kGreen) == "green");
}

TEST(EnumNames, UnknownNameAndValue) {
  EXPECT_FALSE(ParseEnum<Colour>("purple").has_value());
  EXPECT_FALSE(ParseEnum<Colour>("Red").has_value());  // names are exact
  EXPECT_EQ(EnumToString(static_cast<Colour>(7)), "?");
}

TEST(EnumNames, ChoicesInTableOrder) {
  EXPECT_EQ(EnumChoices<Colour>(), (std::vector<std::string>{"red", "green", "blue"}));
  EXPECT_EQ(EnumChoiceList<Colour>(), "red, green or blue");
  EXPECT_EQ(EnumChoiceList<Why>(), "full or late");
}

TEST(CounterFields, CoverageIsCheckedAtCompileTime) {
  static_assert(CountersCovered<TestCounters>());
  static_assert(!CountersCovered<Uncovered>());
}

TEST(CounterFields, SumAndVisitEveryFieldAndDropReason) {
  TestCounters a, b;
  a.sent = 1;
  a.received = 2;
  a.drops = {3, 4};
  b.sent = 10;
  b.received = 20;
  b.drops = {30, 40};
  AddCounters(a, b);
  std::map<std::string, uint64_t> seen;
  std::vector<std::string> order;
  ForEachCounter(a, [&](std::string_view name, uint64_t v) {
    seen[std::string(name)] = v;
    order.emplace_back(name);
  });
  EXPECT_EQ(order, (std::vector<std::string>{"sent", "received", "drop_full", "drop_late"}));
  EXPECT_EQ(seen["sent"], 11u);
  EXPECT_EQ(seen["received"], 22u);
  EXPECT_EQ(seen["drop_full"], 33u);
  EXPECT_EQ(seen["drop_late"], 44u);
}

}  // namespace
}  // namespace swarmnet
