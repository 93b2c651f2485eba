// The DSR Options header (RFC 4728 §6.1), carried as IP protocol 48 between
// the IPv4 header and the transport header.
//
//    0                   1                   2                   3
//    0 1 2 3 4 5 6 7 8 9 0 1 2 3 4 5 6 7 8 9 0 1 2 3 4 5 6 7 8 9 0 1
//   +-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+
//   |  Next Header  |F|   Reserved  |        Payload Length         |
//   +-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+
//   .                            Options                            .
//
// Payload Length is the length of the Options in octets, excluding the 4-octet
// fixed portion. F = 1 would make this a DSR Flow State header (§7.1), which
// swarmnet does not implement. §6.1 allows but does not require padding the
// options for alignment and says receivers must not assume alignment, so the
// header may be any length and Emit adds no padding.
#pragma once

#include <cassert>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <span>
#include <type_traits>
#include <variant>
#include <vector>

#include "swarmnet/core/byte-order.h"
#include "swarmnet/core/result.h"
#include "swarmnet/routing/wire/dsr-options.h"

namespace swarmnet::wire {

// IANA protocol number 59, "No Next Header", for DSR packets that carry only
// options (Route Request, Route Reply, Route Error, Ack).
constexpr uint8_t kDsrNoNextHeader = 59;

// Octet offsets of the fixed portion (the only place they are written).
namespace dsr_header_field {
constexpr size_t kNextHeader = 0;
constexpr size_t kFlags = 1;
constexpr uint8_t kFlowState = 0x80;  // F
constexpr uint8_t kReserved = 0x7F;
constexpr size_t kPayloadLength = 2;
constexpr size_t kOptions = 4;  // = the length of the fixed portion
}  // namespace dsr_header_field

template <class B>
class BasicDsrHeaderView;

// Iterates over options whose framing BasicDsrHeaderView::Check already
// validated, so dereferencing never fails. Over a mutable header the options
// are mutable views.
template <class B>
class BasicDsrOptionIterator {
 public:
  using value_type = BasicDsrOptionView<B>;
  using difference_type = std::ptrdiff_t;
  using iterator_category = std::forward_iterator_tag;
  using reference = BasicDsrOptionView<B>;
  using pointer = void;

  BasicDsrOptionIterator() = default;
  BasicDsrOptionView<B> operator*() const {
    assert(offset_ < options_.size());
    return BasicDsrOptionView<B>::Check(options_.subspan(offset_, CurrentSize())).value();
  }
  BasicDsrOptionIterator& operator++() {
    offset_ += CurrentSize();
    return *this;
  }
  BasicDsrOptionIterator operator++(int) {
    BasicDsrOptionIterator old = *this;
    ++*this;
    return old;
  }
  friend bool operator==(const BasicDsrOptionIterator& a, const BasicDsrOptionIterator& b) {
    return a.options_.data() == b.options_.data() && a.offset_ == b.offset_;
  }

 private:
  friend class BasicDsrHeaderView<B>;
  BasicDsrOptionIterator(std::span<B> options, size_t offset)
      : options_(options), offset_(offset) {}
  size_t CurrentSize() const {
    // Framing was validated by BasicDsrHeaderView::Check.
    if (options_[offset_ + dsr_option_field::kType] == dsr_option_type::kPad1) return 1;
    return dsr_option_field::kData + size_t{options_[offset_ + dsr_option_field::kDataLen]};
  }
  std::span<B> options_;
  size_t offset_ = 0;
};

template <class B>
class BasicDsrOptionRange {
 public:
  BasicDsrOptionIterator<B> begin() const { return begin_; }
  BasicDsrOptionIterator<B> end() const { return end_; }

 private:
  friend class BasicDsrHeaderView<B>;
  BasicDsrOptionRange(BasicDsrOptionIterator<B> b, BasicDsrOptionIterator<B> e)
      : begin_(b), end_(e) {}
  BasicDsrOptionIterator<B> begin_, end_;
};

using DsrOptionIterator = BasicDsrOptionIterator<const uint8_t>;
using DsrOptionRange = BasicDsrOptionRange<const uint8_t>;

struct DsrHeaderRepr;

// A view over bytes that start with a DSR Options header. `B` is `const
// uint8_t` (read-only) or `uint8_t` (the fixed portion and, through the
// options' own mutable views, the options can be written in place).
template <class B>
class BasicDsrHeaderView {
  static_assert(std::is_same_v<std::remove_const_t<B>, uint8_t>);

 public:
  static constexpr size_t kFixedLen = dsr_header_field::kOptions;

  //   < 4 bytes                              -> kTruncated
  //   F = 1 (a flow state header, §7.1)      -> kUnsupported
  //   4 + Payload Length > buffer            -> kTruncated
  //   an option runs past Payload Length     -> kMalformed
  static Result<BasicDsrHeaderView> Check(std::span<B> bytes) {
    if (bytes.size() < kFixedLen) return Unexpected{ParseError::kTruncated};
    const BasicDsrHeaderView v(bytes);
    if (v.FlowState()) return Unexpected{ParseError::kUnsupported};
    if (v.HeaderLen() > bytes.size()) return Unexpected{ParseError::kTruncated};
    // Walk the TLV chain once so iteration needs no checks: every option must
    // end inside the Payload Length the header claims (§6.1).
    const auto options = v.OptionBytes();
    size_t offset = 0;
    while (offset < options.size()) {
      auto option = BasicDsrOptionView<B>::Check(options.subspan(offset));
      if (!option) return Unexpected{ParseError::kMalformed};
      offset += option->Size();
    }
    return v;
  }

  uint8_t NextHeader() const { return bytes_[dsr_header_field::kNextHeader]; }
  bool FlowState() const {
    return (bytes_[dsr_header_field::kFlags] & dsr_header_field::kFlowState) != 0;
  }
  uint16_t PayloadLength() const {
    return LoadBe16(bytes_.data() + dsr_header_field::kPayloadLength);
  }
  size_t HeaderLen() const { return kFixedLen + PayloadLength(); }

  BasicDsrOptionRange<B> Options() const {
    const auto o = OptionBytes();
    return BasicDsrOptionRange<B>(BasicDsrOptionIterator<B>(o, 0),
                                  BasicDsrOptionIterator<B>(o, o.size()));
  }
  std::span<B> OptionBytes() const { return bytes_.subspan(kFixedLen, PayloadLength()); }
  // What follows the DSR header (the rest of the buffer given to Check).
  std::span<B> Payload() const { return bytes_.subspan(HeaderLen()); }

  // In-place writers of the fixed portion (mutable views only). Payload
  // Length frames the options: it must keep matching them.
  void SetNextHeader(uint8_t v) requires(!std::is_const_v<B>) {
    bytes_[dsr_header_field::kNextHeader] = v;
  }
  void SetFlowState(bool f) requires(!std::is_const_v<B>) {
    SetFlagBits(dsr_header_field::kFlowState, f);
  }
  void ClearReserved() requires(!std::is_const_v<B>) {
    SetFlagBits(dsr_header_field::kReserved, false);
  }
  void SetPayloadLength(uint16_t v) requires(!std::is_const_v<B>) {
    StoreBe16(bytes_.data() + dsr_header_field::kPayloadLength, v);
  }

 private:
  friend struct DsrHeaderRepr;  // Emit writes a header into bytes that do not hold one yet
  explicit BasicDsrHeaderView(std::span<B> b) : bytes_(b) {}
  void SetFlagBits(uint8_t mask, bool on) requires(!std::is_const_v<B>) {
    B& o = bytes_[dsr_header_field::kFlags];
    o = static_cast<uint8_t>(on ? (o | mask) : (o & ~mask));
  }

  std::span<B> bytes_;
};

using DsrHeaderView = BasicDsrHeaderView<const uint8_t>;
using DsrHeaderMutView = BasicDsrHeaderView<uint8_t>;

struct DsrHeaderRepr {
  uint8_t next_header = kDsrNoNextHeader;
  // Must stay false for an Options header; Parse never sets it (Check rejects
  // F = 1). Kept so a repr states the whole fixed portion.
  bool flow_state = false;
  std::vector<DsrOptionRepr> options{};  // in wire order, padding included

  // Fails with the first option's error (all options must parse).
  static Result<DsrHeaderRepr> Parse(const DsrHeaderView& view);
  size_t BufferLen() const;  // 4 + options; must be <= 65535 + 4
  // Writes the header through the view's setters, then each option.
  void Emit(std::span<uint8_t> out) const;  // out.size() >= BufferLen()

  // First option of type T, or nullptr.
  template <class T>
  const T* Find() const {
    for (const DsrOptionRepr& o : options) {
      if (const T* t = std::get_if<T>(&o)) return t;
    }
    return nullptr;
  }
  template <class T>
  T* Find() {
    for (DsrOptionRepr& o : options) {
      if (T* t = std::get_if<T>(&o)) return t;
    }
    return nullptr;
  }

  friend bool operator==(const DsrHeaderRepr&, const DsrHeaderRepr&) = default;
};

}  // namespace swarmnet::wire
