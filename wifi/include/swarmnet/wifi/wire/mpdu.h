// A whole MPDU: MAC header, frame body and (optionally) FCS.
//
// Frames on the simulated air carry their FCS so that corruption models can
// flip bits and receivers discard on a bad FCS, as §10.3.2.9 / §9.2.4.8 do; a
// capture of the air (pcap DLT 105 with FCS, or radiotap with the FCS flag)
// then holds exactly what was "sent".
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "swarmnet/core/result.h"
#include "swarmnet/wifi/wire/fcs.h"
#include "swarmnet/wifi/wire/ieee80211-header.h"

namespace swarmnet::wire {

enum class FcsMode : uint8_t { kAbsent, kPresent };

struct MpduRepr {
  Ieee80211HeaderRepr header;
  std::span<const uint8_t> body;  // borrows from the parsed buffer; empty for control frames
};

// Octets of an MPDU with this header and body length.
constexpr size_t MpduLen(const Ieee80211HeaderRepr& h, size_t body_len, FcsMode fcs) {
  return h.BufferLen() + body_len + (fcs == FcsMode::kPresent ? kFcsLen : 0);
}

// Writes the MPDU into exactly MpduLen() octets of `out`. Control frames have
// no body (§9.3.1), so `body` must be empty for them.
void EmitMpdu(const Ieee80211HeaderRepr& h, std::span<const uint8_t> body, FcsMode fcs,
              std::span<uint8_t> out);
std::vector<uint8_t> EmitMpdu(const Ieee80211HeaderRepr& h, std::span<const uint8_t> body,
                              FcsMode fcs);

// With kPresent the FCS is checked first, as a receiver does (kBadChecksum),
// after a length check against the shortest MPDU (10 + 4 octets, kTruncated).
// A control frame with trailing octets is kMalformed.
Result<MpduRepr> ParseMpdu(std::span<const uint8_t> frame, FcsMode fcs);

}  // namespace swarmnet::wire
