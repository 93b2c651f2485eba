// The size on the air of a knowledge message: IPv4 + UDP + 802.11 data
// header + LLC/SNAP + FCS around the message (control/wire/knowledge-message.h).
// The ideal exchange judges a link by the frame the in-band one would send.
#pragma once

#include <cstddef>

#include "swarmnet/control/wire/knowledge-message.h"

namespace swarmnet {

inline constexpr size_t kKnowledgeFrameOverhead = 20 + 8 + 24 + 8 + 4;

constexpr size_t KnowledgeFrameBytes(size_t items) {
  return kKnowledgeFrameOverhead + wire::KnowledgeMessageView::kHeaderLen +
         wire::KnowledgeMessageView::kItemLen * items;
}

}  // namespace swarmnet
