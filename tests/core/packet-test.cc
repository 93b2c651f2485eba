#include "swarmnet/core/packet.h"

#include <gtest/gtest.h>

#include <array>
#include <optional>
#include <span>
#include <stdexcept>
#include <vector>

#include "swarmnet/core/byte-order.h"

namespace swarmnet {
namespace {

// A toy 4-byte header (16-bit type, 16-bit length, big-endian), written and
// read the way protocols do it: into Prepend(n), and from Bytes() before
// RemoveFront(n).
constexpr size_t kToyLen = 4;
void PushToy(Packet& p, uint16_t type, uint16_t length) {
  std::span<uint8_t> out = p.Prepend(kToyLen);
  StoreBe16(out.data(), type);
  StoreBe16(out.data() + 2, length);
}
struct Toy {
  uint16_t type, length;
  friend bool operator==(const Toy&, const Toy&) = default;
};
std::optional<Toy> PopToy(Packet& p) {
  if (p.Size() < kToyLen) return std::nullopt;
  const Toy t{LoadBe16(p.Bytes().data()), LoadBe16(p.Bytes().data() + 2)};
  p.RemoveFront(kToyLen);
  return t;
}

struct FlowTag {
  uint32_t flow;
  int64_t sent_ns;
};

TEST(Packet, PushAndPopHeadersWithoutCopying) {
  Packet p(100);
  const uint8_t* payload = p.Bytes().data();
  PushToy(p, 0x0800, 104);
  EXPECT_EQ(p.Size(), 104u);
  EXPECT_EQ(p.Bytes()[0], 0x08);
  EXPECT_EQ(p.Bytes()[1], 0x00);
  EXPECT_EQ(p.Bytes().data() + 4, payload);  // same buffer: pushed into head room
  auto h = PopToy(p);
  ASSERT_TRUE(h);
  EXPECT_EQ(*h, (Toy{0x0800, 104}));
  EXPECT_EQ(p.Size(), 100u);
  EXPECT_EQ(p.Bytes().data(), payload);
}

TEST(Packet, TrailersAtTheBack) {
  Packet p = Packet::FromBytes(std::vector<uint8_t>{1, 2, 3});
  auto fcs = p.Append(4);
  fcs[0] = 0xde;
  fcs[3] = 0xef;
  EXPECT_EQ(p.Size(), 7u);
  EXPECT_EQ(p.Bytes()[3], 0xde);
  p.RemoveBack(4);
  EXPECT_EQ(p.Size(), 3u);
  EXPECT_EQ(p.Bytes()[2], 3);
}

TEST(Packet, RemovingMoreThanThePacketThrowsAndLeavesIt) {
  Packet p = Packet::FromBytes(std::vector<uint8_t>{1, 2, 3});
  EXPECT_FALSE(PopToy(p));
  EXPECT_EQ(p.Size(), 3u);
  EXPECT_THROW(p.RemoveFront(4), std::out_of_range);
  EXPECT_THROW(p.RemoveBack(4), std::out_of_range);
  EXPECT_EQ(p.Size(), 3u);
  EXPECT_EQ(p.Bytes()[0], 1);
}

TEST(Packet, CopiesShareTheBufferUntilWritten) {
  Packet original(1000);
  original.MutableBytes()[0] = 42;
  std::vector<Packet> receivers(50, original);  // a broadcast to 50 receivers
  EXPECT_EQ(original.UseCount(), 51u);
  for (const Packet& r : receivers) EXPECT_EQ(r.Bytes().data(), original.Bytes().data());
  // A receiver popping a header moves only its own window.
  receivers[0].RemoveFront(10);
  EXPECT_EQ(receivers[0].Size(), 990u);
  EXPECT_EQ(original.Size(), 1000u);
  EXPECT_EQ(original.UseCount(), 51u);
  // Writing copies for the writer alone.
  receivers[1].MutableBytes()[0] = 7;
  EXPECT_EQ(receivers[1].UseCount(), 1u);
  EXPECT_EQ(original.UseCount(), 50u);
  EXPECT_EQ(original.Bytes()[0], 42);
  EXPECT_EQ(receivers[2].Bytes()[0], 42);
  EXPECT_EQ(receivers[1].Bytes()[0], 7);
}

TEST(Packet, PushOnSharedPacketCopiesAndKeepsOthersIntact) {
  Packet a = Packet::FromBytes(std::vector<uint8_t>{9, 9});
  Packet b = a;
  PushToy(b, 1, 2);
  PushToy(a, 3, 4);
  EXPECT_EQ(b.Size(), 6u);
  EXPECT_EQ(a.Size(), 6u);
  EXPECT_EQ(b.Bytes()[1], 1);
  EXPECT_EQ(a.Bytes()[1], 3);
  EXPECT_EQ(a.Bytes()[4], 9);
  EXPECT_EQ(b.Bytes()[5], 9);
}

TEST(Packet, GrowsBeyondHeadroomAndTailroom) {
  Packet p(10, /*headroom=*/2, /*tailroom=*/0);
  PushToy(p, 5, 6);
  auto t = p.Append(20);
  EXPECT_EQ(t.size(), 20u);
  EXPECT_EQ(p.Size(), 34u);
  EXPECT_EQ(p.Bytes()[1], 5);
}

TEST(Packet, TagsRideAlongAndAreCopied) {
  Packet p(10);
  p.SetUid(77);
  EXPECT_TRUE(p.AddTag(FlowTag{3, 12345}));
  Packet q = p;
  auto t = q.GetTag<FlowTag>();
  ASSERT_TRUE(t);
  EXPECT_EQ(t->flow, 3u);
  EXPECT_EQ(t->sent_ns, 12345);
  EXPECT_EQ(q.Uid(), 77u);
  EXPECT_FALSE(q.GetTag<int>());
  EXPECT_TRUE(q.RemoveTag<FlowTag>());
  EXPECT_FALSE(q.GetTag<FlowTag>());
  EXPECT_TRUE(p.GetTag<FlowTag>());  // the other holder keeps its tag
  EXPECT_EQ(q.Size(), 10u);          // tags are not bytes
}

TEST(Packet, TagListIsBounded) {
  Packet p(1);
  EXPECT_TRUE(p.AddTag<uint8_t>(1));
  EXPECT_TRUE(p.AddTag<uint16_t>(2));
  EXPECT_TRUE(p.AddTag<uint32_t>(3));
  EXPECT_TRUE(p.AddTag<uint64_t>(4));
  EXPECT_FALSE(p.AddTag<int>(5));
  EXPECT_TRUE(p.AddTag<uint16_t>(9));  // replacing an existing one still works
  EXPECT_EQ(*p.GetTag<uint16_t>(), 9);
}

TEST(Packet, DefaultPacketIsEmptyAndUsable) {
  Packet p;
  EXPECT_EQ(p.Size(), 0u);
  EXPECT_EQ(p.UseCount(), 0u);
  PushToy(p, 1, 1);
  EXPECT_EQ(p.Size(), 4u);
}

TEST(Packet, MoveLeavesSourceEmpty) {
  Packet p(10);
  Packet q = std::move(p);
  EXPECT_EQ(q.Size(), 10u);
  EXPECT_EQ(q.UseCount(), 1u);
  EXPECT_EQ(p.UseCount(), 0u);  // NOLINT(bugprone-use-after-move): defined as empty
}

}  // namespace
}  // namespace swarmnet
