#include "swarmnet/control/wire/relay-message.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "swarmnet/core/byte-order.h"

namespace swarmnet::wire {

namespace {

constexpr size_t kType = 1;
constexpr size_t kReasons = 2;
constexpr size_t kVehicle = 4;
constexpr size_t kSequence = 8;
constexpr size_t kRelayX = 12;
constexpr size_t kRelayY = 16;
constexpr size_t kSent = 20;

int32_t RelayToMm(double metres) {
  const double mm = std::round(metres * 1000);
  if (!std::isfinite(mm) || mm < std::numeric_limits<int32_t>::min() ||
      mm > std::numeric_limits<int32_t>::max()) {
    throw std::invalid_argument("RelayMessage: coordinate not representable in int32 mm");
  }
  return static_cast<int32_t>(mm);
}

}  // namespace

Result<RelayMessageView> RelayMessageView::Check(std::span<const uint8_t> bytes) {
  if (bytes.size() < kLen) return Unexpected(ParseError::kTruncated);
  return RelayMessageView(bytes);
}

uint16_t RelayMessageView::Reasons() const { return LoadBe16(bytes_, kReasons); }
uint32_t RelayMessageView::Vehicle() const { return LoadBe32(bytes_, kVehicle); }
uint32_t RelayMessageView::Sequence() const { return LoadBe32(bytes_, kSequence); }
int32_t RelayMessageView::XMm() const { return static_cast<int32_t>(LoadBe32(bytes_, kRelayX)); }
int32_t RelayMessageView::YMm() const { return static_cast<int32_t>(LoadBe32(bytes_, kRelayY)); }
int64_t RelayMessageView::SentNs() const { return static_cast<int64_t>(LoadBe64(bytes_, kSent)); }

Result<RelayMessageRepr> RelayMessageRepr::Parse(const RelayMessageView& v) {
  if (v.Version() != RelayMessageView::kVersion) return Unexpected(ParseError::kUnsupported);
  const uint8_t type = v.Type();
  const uint16_t reasons = v.Reasons();
  if (v.TrailingLen() != 0 || (type != 1 && type != 2) || (reasons & ~kRelayReasonsKnown) != 0 ||
      (type == 1 && reasons == 0) || v.Sequence() == 0 || v.SentNs() < 0) {
    return Unexpected(ParseError::kMalformed);
  }
  RelayMessageRepr r;
  r.type = static_cast<RelayMessageType>(type);
  r.reasons = reasons;
  r.vehicle = v.Vehicle();
  r.sequence = v.Sequence();
  r.position = {v.XMm() / 1000.0, v.YMm() / 1000.0};
  r.sent = NanoSeconds(v.SentNs());
  return r;
}

Result<RelayMessageRepr> RelayMessageRepr::Parse(std::span<const uint8_t> bytes) {
  auto view = RelayMessageView::Check(bytes);
  if (!view) return Unexpected(view.error());
  return Parse(*view);
}

void RelayMessageRepr::Emit(std::span<uint8_t> out) const {
  if (out.size() < BufferLen()) throw std::invalid_argument("RelayMessage: buffer too short");
  if (sequence == 0) throw std::invalid_argument("RelayMessage: sequence must be >= 1");
  if ((reasons & ~kRelayReasonsKnown) != 0 ||
      (type == RelayMessageType::kRequest && reasons == 0)) {
    throw std::invalid_argument("RelayMessage: reasons must be known bits, >= 1 for a request");
  }
  if (sent.NanoSeconds() < 0) throw std::invalid_argument("RelayMessage: negative time");
  out[0] = RelayMessageView::kVersion;
  out[kType] = static_cast<uint8_t>(type);
  StoreBe16(out, kReasons, reasons);
  StoreBe32(out, kVehicle, vehicle);
  StoreBe32(out, kSequence, sequence);
  StoreBe32(out, kRelayX, static_cast<uint32_t>(RelayToMm(position.x)));
  StoreBe32(out, kRelayY, static_cast<uint32_t>(RelayToMm(position.y)));
  StoreBe64(out, kSent, static_cast<uint64_t>(sent.NanoSeconds()));
}

}  // namespace swarmnet::wire
