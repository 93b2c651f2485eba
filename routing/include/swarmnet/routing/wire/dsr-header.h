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

#include <cstddef>
#include <cstdint>
#include <iterator>
#include <span>
#include <variant>
#include <vector>

#include "swarmnet/core/result.h"
#include "swarmnet/routing/wire/dsr-options.h"

namespace swarmnet::wire {

// IANA protocol number 59, "No Next Header", for DSR packets that carry only
// options (Route Request, Route Reply, Route Error, Ack).
constexpr uint8_t kDsrNoNextHeader = 59;

// Iterates over options whose framing DsrHeaderView::Check already validated,
// so dereferencing never fails.
class DsrOptionIterator {
 public:
  using value_type = DsrOptionView;
  using difference_type = std::ptrdiff_t;
  using iterator_category = std::forward_iterator_tag;
  using reference = DsrOptionView;
  using pointer = void;

  DsrOptionIterator() = default;
  DsrOptionView operator*() const;
  DsrOptionIterator& operator++();
  DsrOptionIterator operator++(int) {
    DsrOptionIterator old = *this;
    ++*this;
    return old;
  }
  friend bool operator==(const DsrOptionIterator& a, const DsrOptionIterator& b) {
    return a.options_.data() == b.options_.data() && a.offset_ == b.offset_;
  }

 private:
  friend class DsrHeaderView;
  DsrOptionIterator(std::span<const uint8_t> options, size_t offset)
      : options_(options), offset_(offset) {}
  size_t CurrentSize() const;
  std::span<const uint8_t> options_;
  size_t offset_ = 0;
};

class DsrOptionRange {
 public:
  DsrOptionIterator begin() const { return begin_; }
  DsrOptionIterator end() const { return end_; }

 private:
  friend class DsrHeaderView;
  DsrOptionRange(DsrOptionIterator b, DsrOptionIterator e) : begin_(b), end_(e) {}
  DsrOptionIterator begin_, end_;
};

class DsrHeaderView {
 public:
  static constexpr size_t kFixedLen = 4;

  //   < 4 bytes                              -> kTruncated
  //   F = 1 (a flow state header, §7.1)      -> kUnsupported
  //   4 + Payload Length > buffer            -> kTruncated
  //   an option runs past Payload Length     -> kMalformed
  static Result<DsrHeaderView> Check(std::span<const uint8_t> bytes);

  uint8_t NextHeader() const { return bytes_[0]; }
  bool FlowState() const { return (bytes_[1] & 0x80) != 0; }
  uint16_t PayloadLength() const;
  size_t HeaderLen() const { return kFixedLen + PayloadLength(); }

  DsrOptionRange Options() const;
  std::span<const uint8_t> OptionBytes() const {
    return bytes_.subspan(kFixedLen, PayloadLength());
  }
  // What follows the DSR header (the rest of the buffer given to Check).
  std::span<const uint8_t> Payload() const { return bytes_.subspan(HeaderLen()); }

 private:
  explicit DsrHeaderView(std::span<const uint8_t> b) : bytes_(b) {}
  std::span<const uint8_t> bytes_;
};

struct DsrHeaderRepr {
  uint8_t next_header = kDsrNoNextHeader;
  // Must stay false for an Options header; Parse never sets it (Check rejects
  // F = 1). Kept so a repr states the whole fixed portion.
  bool flow_state = false;
  std::vector<DsrOptionRepr> options{};  // in wire order, padding included

  // Fails with the first option's error (all options must parse).
  static Result<DsrHeaderRepr> Parse(const DsrHeaderView& view);
  size_t BufferLen() const;                 // 4 + options; must be <= 65535 + 4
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
