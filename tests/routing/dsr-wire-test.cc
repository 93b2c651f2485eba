// Tests for the DSR Options header and options (RFC 4728 §6). Expected bytes
// are assembled by hand from the §6.x format figures.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "swarmnet/routing/wire/dsr-header.h"
#include "swarmnet/routing/wire/dsr-options.h"

namespace swarmnet::wire {
namespace {

Ipv4Address WireNode(uint8_t n) { return Ipv4Address(10, 0, 0, n); }

template <class T>
std::vector<uint8_t> EmitOption(const T& o) {
  std::vector<uint8_t> out(o.BufferLen(), 0xCC);
  o.Emit(out);
  return out;
}

template <class T>
T ParseOption(const std::vector<uint8_t>& bytes) {
  auto view = DsrOptionView::Check(bytes);
  EXPECT_TRUE(view);
  EXPECT_EQ(view->Size(), bytes.size());
  auto parsed = ParseDsrOption(*view);
  EXPECT_TRUE(parsed);
  EXPECT_TRUE(std::holds_alternative<T>(*parsed));
  return std::get<T>(*parsed);
}

ParseError OptionError(const std::vector<uint8_t>& bytes) {
  auto parsed = ParseDsrOption(*DsrOptionView::Check(bytes));
  EXPECT_FALSE(parsed);
  return parsed ? ParseError::kUnsupported : parsed.error();
}

TEST(DsrOptionTest, RouteRequest) {
  const DsrRouteRequestRepr rreq{
      .identification = 0x1234, .target = WireNode(9), .addresses = {WireNode(1), WireNode(2)}};
  const std::vector<uint8_t> expected = {
      0x01, 0x0e,              // type 1, Opt Data Len 6 + 4*2 = 14
      0x12, 0x34,              // Identification
      0x0a, 0x00, 0x00, 0x09,  // Target Address
      0x0a, 0x00, 0x00, 0x01,  // Address[1]
      0x0a, 0x00, 0x00, 0x02,  // Address[2]
  };
  EXPECT_EQ(EmitOption(rreq), expected);
  EXPECT_EQ(ParseOption<DsrRouteRequestRepr>(expected), rreq);
  // The source's own request lists no addresses yet.
  const DsrRouteRequestRepr first{.identification = 1, .target = WireNode(9)};
  EXPECT_EQ(EmitOption(first).size(), 8u);
  EXPECT_EQ(ParseOption<DsrRouteRequestRepr>(EmitOption(first)), first);
}

TEST(DsrOptionTest, RouteReply) {
  const DsrRouteReplyRepr rrep{.last_hop_external = true,
                               .addresses = {WireNode(1), WireNode(5), WireNode(9)}};
  const std::vector<uint8_t> expected = {
      0x02, 0x0d,              // type 2, Opt Data Len 1 + 4*3 = 13
      0x80,                    // L = 1, Reserved 0
      0x0a, 0x00, 0x00, 0x01,  // Address[1]
      0x0a, 0x00, 0x00, 0x05,  // Address[2]
      0x0a, 0x00, 0x00, 0x09,  // Address[3]
  };
  EXPECT_EQ(EmitOption(rrep), expected);
  EXPECT_EQ(ParseOption<DsrRouteReplyRepr>(expected), rrep);
  auto reserved_set = expected;
  reserved_set[2] = 0x7F;  // reserved bits are ignored on receipt; L = 0
  EXPECT_FALSE(ParseOption<DsrRouteReplyRepr>(reserved_set).last_hop_external);
}

TEST(DsrOptionTest, RouteErrorNodeUnreachable) {
  const DsrRouteErrorRepr rerr{.error_type = DsrRouteErrorRepr::kNodeUnreachable,
                               .salvage = 3,
                               .error_source = WireNode(5),
                               .error_destination = WireNode(1),
                               .unreachable_node = WireNode(7)};
  const std::vector<uint8_t> expected = {
      0x03, 0x0e,              // type 3, Opt Data Len 10 + 4 = 14
      0x01,                    // Error Type NODE_UNREACHABLE
      0x03,                    // Reservd 0000, Salvage 0011
      0x0a, 0x00, 0x00, 0x05,  // Error Source Address
      0x0a, 0x00, 0x00, 0x01,  // Error Destination Address
      0x0a, 0x00, 0x00, 0x07,  // Unreachable Node Address (§6.4.1)
  };
  EXPECT_EQ(EmitOption(rerr), expected);
  EXPECT_EQ(ParseOption<DsrRouteErrorRepr>(expected), rerr);
}

TEST(DsrOptionTest, RouteErrorOtherTypes) {
  const DsrRouteErrorRepr unsupported{.error_type = DsrRouteErrorRepr::kOptionNotSupported,
                                      .error_source = WireNode(2),
                                      .error_destination = WireNode(1),
                                      .unsupported_option = 0x85};
  const auto bytes = EmitOption(unsupported);
  ASSERT_EQ(bytes.size(), 13u);
  EXPECT_EQ(bytes[1], 11);  // 10 + 1
  EXPECT_EQ(bytes[12], 0x85);
  EXPECT_EQ(ParseOption<DsrRouteErrorRepr>(bytes), unsupported);

  const DsrRouteErrorRepr flow{.error_type = DsrRouteErrorRepr::kFlowStateNotSupported,
                               .error_source = WireNode(2),
                               .error_destination = WireNode(1)};
  EXPECT_EQ(EmitOption(flow).size(), 12u);
  EXPECT_EQ(ParseOption<DsrRouteErrorRepr>(EmitOption(flow)), flow);

  // Unknown error types (e.g. §7.3.1 UNKNOWN_FLOW = 129) keep their bytes.
  const DsrRouteErrorRepr unknown{.error_type = 129,
                                  .error_source = WireNode(2),
                                  .error_destination = WireNode(1),
                                  .other_type_specific = {10, 0, 0, 9, 0x00, 0x2a}};
  EXPECT_EQ(ParseOption<DsrRouteErrorRepr>(EmitOption(unknown)), unknown);
}

TEST(DsrOptionTest, AckRequestAndAck) {
  const DsrAckRequestRepr req{.identification = 0xabcd};
  EXPECT_EQ(EmitOption(req), (std::vector<uint8_t>{0xa0, 0x02, 0xab, 0xcd}));  // type 160
  EXPECT_EQ(ParseOption<DsrAckRequestRepr>(EmitOption(req)), req);

  const DsrAckRepr ack{
      .identification = 7, .ack_source = WireNode(2), .ack_destination = WireNode(1)};
  const std::vector<uint8_t> expected = {
      0x20, 0x0a,              // type 32, Opt Data Len 10
      0x00, 0x07,              // Identification
      0x0a, 0x00, 0x00, 0x02,  // ACK Source Address
      0x0a, 0x00, 0x00, 0x01,  // ACK Destination Address
  };
  EXPECT_EQ(EmitOption(ack), expected);
  EXPECT_EQ(ParseOption<DsrAckRepr>(expected), ack);
}

TEST(DsrOptionTest, SourceRoute) {
  const DsrSourceRouteRepr sr{.first_hop_external = false,
                              .last_hop_external = true,
                              .salvage = 5,
                              .segments_left = 2,
                              .addresses = {WireNode(2), WireNode(3), WireNode(4)}};
  const std::vector<uint8_t> expected = {
      0x60, 0x0e,  // type 96, Opt Data Len 2 + 4*3 = 14
      // F=0 L=1 Reservd=0000 Salvage=0101 Segs Left=000010:
      // 0 1 0000 01 | 01 000010
      0x41, 0x42, 0x0a, 0x00, 0x00, 0x02,  // Address[1]
      0x0a, 0x00, 0x00, 0x03,              // Address[2]
      0x0a, 0x00, 0x00, 0x04,              // Address[3]
  };
  EXPECT_EQ(EmitOption(sr), expected);
  EXPECT_EQ(ParseOption<DsrSourceRouteRepr>(expected), sr);

  // Each field alone, to catch a shifted mask.
  auto bits = [](const DsrSourceRouteRepr& s) {
    const auto b = EmitOption(s);
    return static_cast<uint16_t>((b[2] << 8) | b[3]);
  };
  EXPECT_EQ(bits({.first_hop_external = true}), 0x8000);
  EXPECT_EQ(bits({.last_hop_external = true}), 0x4000);
  EXPECT_EQ(bits({.salvage = 15}), 0x03C0);
  std::vector<Ipv4Address> many(63, WireNode(1));
  EXPECT_EQ(bits({.segments_left = 63, .addresses = many}), 0x003F);
  EXPECT_EQ(EmitOption(DsrSourceRouteRepr{.addresses = many})[1], 254);
}

TEST(DsrOptionTest, TypedViewsReadTheFigures) {
  // The views read the hand-assembled bytes of the tests above field by field.
  const std::vector<uint8_t> sr_bytes = {0x60, 0x0e, 0x41, 0x42, 10, 0, 0, 2,
                                         10,   0,    0,    3,    10, 0, 0, 4};
  auto sr = DsrSourceRouteView::Check(*DsrOptionView::Check(sr_bytes));
  ASSERT_TRUE(sr);
  EXPECT_EQ(sr->Type(), dsr_option_type::kSourceRoute);
  EXPECT_FALSE(sr->FirstHopExternal());
  EXPECT_TRUE(sr->LastHopExternal());
  EXPECT_EQ(sr->Salvage(), 5);
  EXPECT_EQ(sr->SegmentsLeft(), 2);
  ASSERT_EQ(sr->AddressCount(), 3u);
  EXPECT_EQ(sr->Address(0), WireNode(2));
  EXPECT_EQ(sr->Address(2), WireNode(4));

  const std::vector<uint8_t> rerr_bytes = {0x03, 0x0e, 0x01, 0xF3, 10, 0, 0, 5,
                                           10,   0,    0,    1,    10, 0, 0, 7};
  auto rerr = DsrRouteErrorView::Check(*DsrOptionView::Check(rerr_bytes));
  ASSERT_TRUE(rerr);
  EXPECT_EQ(rerr->ErrorType(), DsrRouteErrorRepr::kNodeUnreachable);
  EXPECT_EQ(rerr->Salvage(), 3);  // the reserved nibble is not salvage
  EXPECT_EQ(rerr->ErrorSource(), WireNode(5));
  EXPECT_EQ(rerr->ErrorDestination(), WireNode(1));
  EXPECT_EQ(rerr->UnreachableNode(), WireNode(7));

  // A typed check refuses an Opt Data Len its layout cannot have.
  const std::vector<uint8_t> short_ack = {0x20, 0x02, 0x00, 0x07};
  EXPECT_EQ(DsrAckView::Check(*DsrOptionView::Check(short_ack)).error(), ParseError::kMalformed);
  EXPECT_TRUE(DsrAckRequestView::Check(*DsrOptionView::Check(short_ack)));
}

TEST(DsrOptionTest, SettersRoundTripThroughParse) {
  // Every option written field by field through its mutable view parses to
  // the repr whose Emit writes the same bytes.
  std::vector<uint8_t> rreq_bytes(DsrRouteRequestRepr{.addresses = {WireNode(1)}}.BufferLen(), 0);
  rreq_bytes[0] = dsr_option_type::kRouteRequest;
  rreq_bytes[1] = static_cast<uint8_t>(rreq_bytes.size() - 2);
  auto rreq = DsrRouteRequestMutView::Check(*DsrOptionMutView::Check(rreq_bytes));
  ASSERT_TRUE(rreq);
  rreq->SetIdentification(0xBEEF);
  rreq->SetTarget(WireNode(9));
  rreq->SetAddress(0, WireNode(1));
  const DsrRouteRequestRepr rreq_repr{
      .identification = 0xBEEF, .target = WireNode(9), .addresses = {WireNode(1)}};
  EXPECT_EQ(ParseOption<DsrRouteRequestRepr>(rreq_bytes), rreq_repr);
  EXPECT_EQ(EmitOption(rreq_repr), rreq_bytes);

  std::vector<uint8_t> rrep_bytes = {0x02, 0x05, 0x7F, 0, 0, 0, 0};  // reserved bits set
  auto rrep = DsrRouteReplyMutView::Check(*DsrOptionMutView::Check(rrep_bytes));
  ASSERT_TRUE(rrep);
  rrep->SetLastHopExternal(true);
  rrep->ClearReserved();
  rrep->SetAddress(0, WireNode(3));
  const DsrRouteReplyRepr rrep_repr{.last_hop_external = true, .addresses = {WireNode(3)}};
  EXPECT_EQ(ParseOption<DsrRouteReplyRepr>(rrep_bytes), rrep_repr);
  EXPECT_EQ(EmitOption(rrep_repr), rrep_bytes);

  std::vector<uint8_t> ack_bytes = {0x20, 0x0a, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  auto ack = DsrAckMutView::Check(*DsrOptionMutView::Check(ack_bytes));
  ASSERT_TRUE(ack);
  ack->SetIdentification(7);
  ack->SetAckSource(WireNode(2));
  ack->SetAckDestination(WireNode(1));
  const DsrAckRepr ack_repr{
      .identification = 7, .ack_source = WireNode(2), .ack_destination = WireNode(1)};
  EXPECT_EQ(ParseOption<DsrAckRepr>(ack_bytes), ack_repr);
  EXPECT_EQ(EmitOption(ack_repr), ack_bytes);

  std::vector<uint8_t> rerr_bytes = {0x03, 0x0b, 0, 0xF0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  auto rerr = DsrRouteErrorMutView::Check(*DsrOptionMutView::Check(rerr_bytes));
  ASSERT_TRUE(rerr);
  rerr->SetErrorType(DsrRouteErrorRepr::kOptionNotSupported);
  rerr->SetSalvage(0x1F);  // masked to 4 bits, reserved nibble kept...
  EXPECT_EQ(rerr_bytes[3], 0xFF);
  rerr->ClearReserved();  // ...until cleared
  rerr->SetErrorSource(WireNode(2));
  rerr->SetErrorDestination(WireNode(1));
  rerr->SetUnsupportedOption(0x85);
  const DsrRouteErrorRepr rerr_repr{.error_type = DsrRouteErrorRepr::kOptionNotSupported,
                                    .salvage = 0x0F,
                                    .error_source = WireNode(2),
                                    .error_destination = WireNode(1),
                                    .unsupported_option = 0x85};
  EXPECT_EQ(ParseOption<DsrRouteErrorRepr>(rerr_bytes), rerr_repr);
  EXPECT_EQ(EmitOption(rerr_repr), rerr_bytes);
}

TEST(DsrOptionTest, SegmentsLeftRewriteInPlace) {
  const DsrSourceRouteRepr sr{.first_hop_external = true,
                              .last_hop_external = true,
                              .salvage = 9,
                              .segments_left = 3,
                              .addresses = {WireNode(2), WireNode(3), WireNode(4)}};
  auto bytes = EmitOption(sr);
  bytes[2] |= 0x3C;  // set the reserved bits: the rewrite must keep them
  auto view = DsrSourceRouteMutView::Check(*DsrOptionMutView::Check(bytes));
  ASSERT_TRUE(view);
  DsrSourceRouteRepr expected = sr;
  for (int left = 3; left > 0; --left) {
    ASSERT_TRUE(view->DecrementSegmentsLeft());
    expected.segments_left = static_cast<uint8_t>(left - 1);
    EXPECT_EQ(view->SegmentsLeft(), left - 1);
    EXPECT_EQ(ParseOption<DsrSourceRouteRepr>(bytes), expected);
    auto reemitted = EmitOption(expected);
    reemitted[2] |= 0x3C;
    EXPECT_EQ(bytes, reemitted);  // only the Segs Left bits changed
  }
  const auto at_zero = bytes;
  EXPECT_FALSE(view->DecrementSegmentsLeft());
  EXPECT_EQ(bytes, at_zero);
  // SetSegmentsLeft masks to the field's 6 bits and touches nothing else.
  view->SetSegmentsLeft(0xFF);
  EXPECT_EQ(view->SegmentsLeft(), 0x3F);
  EXPECT_EQ(view->Salvage(), 9);
  EXPECT_TRUE(view->FirstHopExternal());
  EXPECT_TRUE(view->LastHopExternal());
}

TEST(DsrOptionTest, Padding) {
  EXPECT_EQ(EmitOption(DsrPad1Repr{}), (std::vector<uint8_t>{224}));
  EXPECT_EQ(EmitOption(DsrPadNRepr{.data_len = 3}), (std::vector<uint8_t>{0, 3, 0, 0, 0}));
  EXPECT_EQ(ParseOption<DsrPadNRepr>({0, 2, 0, 0}).data_len, 2);
  EXPECT_EQ(ParseOption<DsrPadNRepr>({0, 0}).data_len, 0);
}

TEST(DsrOptionTest, UnknownOptionActionsFollowRfc4728Section6_1) {
  // Top bit: send OPTION_NOT_SUPPORTED; next two: 00 ignore, 01 remove,
  // 10 mark, 11 drop.
  EXPECT_EQ(UnknownOptionAction(0x05), DsrUnknownOptionAction::kIgnore);
  EXPECT_EQ(UnknownOptionAction(0x25), DsrUnknownOptionAction::kRemove);
  EXPECT_EQ(UnknownOptionAction(0x45), DsrUnknownOptionAction::kMark);
  EXPECT_EQ(UnknownOptionAction(0x65), DsrUnknownOptionAction::kDrop);
  EXPECT_FALSE(UnknownOptionWantsRouteError(0x65));
  EXPECT_TRUE(UnknownOptionWantsRouteError(0x85));
  // What the defined types ask of a node that lacks them: a node without
  // source routing must drop (96 = 011xxxxx); an unknown Ack Request is
  // removed and reported (160 = 101xxxxx); flow-state Timeout (128) is
  // ignored but reported.
  EXPECT_EQ(UnknownOptionAction(dsr_option_type::kSourceRoute), DsrUnknownOptionAction::kDrop);
  EXPECT_EQ(UnknownOptionAction(dsr_option_type::kAckRequest), DsrUnknownOptionAction::kRemove);
  EXPECT_TRUE(UnknownOptionWantsRouteError(dsr_option_type::kAckRequest));
  EXPECT_EQ(UnknownOptionAction(dsr_option_type::kTimeout), DsrUnknownOptionAction::kIgnore);
  EXPECT_TRUE(UnknownOptionWantsRouteError(dsr_option_type::kTimeout));

  // The flow-state Timeout option (§7.2.1) is not implemented: kept verbatim.
  auto timeout = ParseOption<DsrUnknownOptionRepr>({128, 2, 0x01, 0x2c});
  EXPECT_EQ(timeout.type, 128);
  EXPECT_EQ(timeout.data, (std::vector<uint8_t>{0x01, 0x2c}));
  EXPECT_EQ(timeout.Action(), DsrUnknownOptionAction::kIgnore);
  EXPECT_EQ(EmitOption(timeout), (std::vector<uint8_t>{128, 2, 0x01, 0x2c}));
  auto marked = ParseOption<DsrUnknownOptionRepr>({0x45, 1, 0x00});
  marked.Mark();
  EXPECT_EQ(EmitOption(marked), (std::vector<uint8_t>{0x45, 1, 0x80}));
}

TEST(DsrOptionTest, MalformedOptions) {
  EXPECT_EQ(OptionError({1, 5, 0, 0, 0, 0, 0}), ParseError::kMalformed);        // RREQ len < 6
  EXPECT_EQ(OptionError({1, 7, 0, 0, 0, 0, 0, 0, 0}), ParseError::kMalformed);  // 6 + 1
  EXPECT_EQ(OptionError({2, 0}), ParseError::kMalformed);                       // RREP len 0
  EXPECT_EQ(OptionError({2, 3, 0, 0, 0}), ParseError::kMalformed);              // RREP 1 + 2
  EXPECT_EQ(OptionError({3, 9, 1, 0, 0, 0, 0, 0, 0, 0, 0}), ParseError::kMalformed);  // < 10
  // NODE_UNREACHABLE without its 4-octet address.
  EXPECT_EQ(OptionError({3, 10, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0}), ParseError::kMalformed);
  EXPECT_EQ(OptionError({160, 3, 0, 0, 0}), ParseError::kMalformed);  // AckReq len != 2
  EXPECT_EQ(OptionError({32, 9, 0, 0, 0, 0, 0, 0, 0, 0, 0}), ParseError::kMalformed);  // Ack
  EXPECT_EQ(OptionError({96, 3, 0, 0, 0}), ParseError::kMalformed);                    // SR 2 + 1
  // Segs Left 2 with one address.
  EXPECT_EQ(OptionError({96, 6, 0x00, 0x02, 10, 0, 0, 1}), ParseError::kMalformed);
  EXPECT_EQ(DsrOptionView::Check({}).error(), ParseError::kTruncated);
  EXPECT_EQ(DsrOptionView::Check(std::vector<uint8_t>{1}).error(), ParseError::kTruncated);
  EXPECT_EQ(DsrOptionView::Check(std::vector<uint8_t>{1, 6, 0}).error(), ParseError::kTruncated);
}

// ---- The DSR Options header ----

TEST(DsrHeaderTest, EmitIsByteExact) {
  const DsrHeaderRepr h{
      .next_header = 17,
      .options = {DsrAckRequestRepr{.identification = 0x0102},
                  DsrSourceRouteRepr{.segments_left = 1, .addresses = {WireNode(2)}}}};
  const std::vector<uint8_t> expected = {
      0x11, 0x00, 0x00, 0x0c,  // Next Header UDP, F = 0, Payload Length 12
      0xa0, 0x02, 0x01, 0x02,  // Ack Request
      0x60, 0x06, 0x00, 0x01,  // Source Route, Segs Left 1
      0x0a, 0x00, 0x00, 0x02,  // Address[1]
  };
  ASSERT_EQ(h.BufferLen(), expected.size());
  std::vector<uint8_t> out(h.BufferLen());
  h.Emit(out);
  EXPECT_EQ(out, expected);
}

TEST(DsrHeaderTest, EmitOverGarbageAndMutableOptions) {
  const DsrHeaderRepr h{
      .next_header = 17,
      .options = {DsrAckRequestRepr{.identification = 0x0102},
                  DsrSourceRouteRepr{.segments_left = 1, .addresses = {WireNode(2)}}}};
  std::vector<uint8_t> out(h.BufferLen() + 2, 0xFF);
  h.Emit(out);
  EXPECT_EQ(out[1], 0x00);              // F and the reserved bits written as zero
  EXPECT_EQ(out[h.BufferLen()], 0xFF);  // nothing past the header
  auto back = DsrHeaderRepr::Parse(*DsrHeaderView::Check(out));
  ASSERT_TRUE(back);
  EXPECT_EQ(*back, h);

  // The options of a mutable header are mutable views: a relay's rewrite.
  auto v = DsrHeaderMutView::Check(out);
  ASSERT_TRUE(v);
  for (DsrOptionMutView o : v->Options()) {
    if (o.Type() == dsr_option_type::kSourceRoute) {
      ASSERT_TRUE(DsrSourceRouteMutView::Check(o)->DecrementSegmentsLeft());
    }
  }
  DsrHeaderRepr relayed = h;
  relayed.Find<DsrSourceRouteRepr>()->segments_left = 0;
  EXPECT_EQ(*DsrHeaderRepr::Parse(*DsrHeaderView::Check(out)), relayed);
  // The fixed portion's setters.
  v->SetNextHeader(kDsrNoNextHeader);
  v->SetFlowState(true);
  EXPECT_EQ(DsrHeaderView::Check(out).error(), ParseError::kUnsupported);
  v->SetFlowState(false);
  EXPECT_EQ(DsrHeaderView::Check(out)->NextHeader(), kDsrNoNextHeader);
}

TEST(DsrHeaderTest, ParseIterateAndRoundTrip) {
  const DsrHeaderRepr h{
      .next_header = kDsrNoNextHeader,
      .options = {DsrRouteRequestRepr{
                      .identification = 9, .target = WireNode(4), .addresses = {WireNode(1)}},
                  DsrPad1Repr{}, DsrPadNRepr{.data_len = 1},
                  DsrRouteErrorRepr{.error_source = WireNode(3),
                                    .error_destination = WireNode(1),
                                    .unreachable_node = WireNode(4)},
                  DsrUnknownOptionRepr{.type = 0x85, .data = {1, 2, 3}}}};
  std::vector<uint8_t> bytes(h.BufferLen() + 3);
  h.Emit(bytes);
  bytes[h.BufferLen()] = 0xAA;  // payload after the header
  auto v = DsrHeaderView::Check(bytes);
  ASSERT_TRUE(v);
  EXPECT_EQ(v->NextHeader(), 59);
  EXPECT_FALSE(v->FlowState());
  EXPECT_EQ(v->PayloadLength(), h.BufferLen() - 4);
  ASSERT_EQ(v->Payload().size(), 3u);
  EXPECT_EQ(v->Payload()[0], 0xAA);
  std::vector<uint8_t> types;
  for (const DsrOptionView o : v->Options()) types.push_back(o.Type());
  EXPECT_EQ(types, (std::vector<uint8_t>{1, 224, 0, 3, 0x85}));
  auto back = DsrHeaderRepr::Parse(*v);
  ASSERT_TRUE(back);
  EXPECT_EQ(*back, h);
  ASSERT_NE(back->Find<DsrRouteErrorRepr>(), nullptr);
  EXPECT_EQ(back->Find<DsrRouteErrorRepr>()->unreachable_node, WireNode(4));
  EXPECT_EQ(back->Find<DsrAckRepr>(), nullptr);
}

TEST(DsrHeaderTest, EmptyOptionsAndCheckErrors) {
  const std::vector<uint8_t> empty = {59, 0, 0, 0};
  auto v = DsrHeaderView::Check(empty);
  ASSERT_TRUE(v);
  EXPECT_EQ(v->Options().begin(), v->Options().end());
  EXPECT_TRUE(DsrHeaderRepr::Parse(*v)->options.empty());

  EXPECT_EQ(DsrHeaderView::Check(std::vector<uint8_t>{59, 0, 0}).error(), ParseError::kTruncated);
  // Payload Length 4 with only 3 option bytes present.
  EXPECT_EQ(DsrHeaderView::Check(std::vector<uint8_t>{59, 0, 0, 4, 0xa0, 2, 0}).error(),
            ParseError::kTruncated);
  // An option (Ack Request, 4 bytes) overrunning Payload Length 3.
  EXPECT_EQ(DsrHeaderView::Check(std::vector<uint8_t>{59, 0, 0, 3, 0xa0, 2, 0, 0}).error(),
            ParseError::kMalformed);
  // Payload Length 1 holding a non-Pad1 type with no length octet.
  EXPECT_EQ(DsrHeaderView::Check(std::vector<uint8_t>{59, 0, 0, 1, 0xa0, 2}).error(),
            ParseError::kMalformed);
  // F = 1: a DSR Flow State header (§7.1), not implemented.
  EXPECT_EQ(DsrHeaderView::Check(std::vector<uint8_t>{17, 0x80, 0, 0}).error(),
            ParseError::kUnsupported);
  // Framing fine but an option's content bad: the header parse reports it.
  const std::vector<uint8_t> bad_sr = {59, 0, 0, 4, 96, 2, 0x00, 0x01};  // Segs Left 1, n = 0
  auto bv = DsrHeaderView::Check(bad_sr);
  ASSERT_TRUE(bv);
  EXPECT_EQ(DsrHeaderRepr::Parse(*bv).error(), ParseError::kMalformed);
}

}  // namespace
}  // namespace swarmnet::wire
