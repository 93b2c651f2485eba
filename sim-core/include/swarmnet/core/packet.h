// A packet: a window [start, end) onto a reference-counted byte buffer with
// head room and tail room.
//
// - Headers are pushed and popped at the front, trailers (FCS) at the back,
//   by moving the window: no copying while there is room. A protocol writes
//   its header into Prepend(n) with its wire repr's Emit and reads it with
//   its wire view over Bytes() before RemoveFront(n) (see routing/wire and
//   wifi/wire); the packet itself knows no header types.
// - Copies share the buffer (copy-on-write): a broadcast handed to 50
//   receivers is one buffer with 50 references; each receiver pops headers by
//   moving its own window. Bytes are copied only when a holder writes while
//   the buffer is shared, or needs more room than is left.
// - Tags and the unique id travel with the buffer; the id is kept by copies
//   (it names the packet, not the copy).
// Reference counts are not atomic: a packet belongs to one Simulation, and a
// Simulation runs on one thread.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <utility>

#include "swarmnet/core/packet-tags.h"

namespace swarmnet {

class Packet {
 public:
  static constexpr uint32_t kDefaultHeadroom = 128;  // 802.11 + LLC + IPv4 + DSR + UDP
  static constexpr uint32_t kDefaultTailroom = 16;   // FCS

  Packet() = default;  // empty, no buffer
  // A zero-filled payload of `size` bytes.
  explicit Packet(size_t size, uint32_t headroom = kDefaultHeadroom,
                  uint32_t tailroom = kDefaultTailroom);
  static Packet FromBytes(std::span<const uint8_t> bytes, uint32_t headroom = kDefaultHeadroom,
                          uint32_t tailroom = kDefaultTailroom);

  Packet(const Packet& o) noexcept : buf_(o.buf_), start_(o.start_), end_(o.end_) { Ref(); }
  Packet(Packet&& o) noexcept
      : buf_(std::exchange(o.buf_, nullptr)),
        start_(std::exchange(o.start_, 0)),
        end_(std::exchange(o.end_, 0)) {}
  Packet& operator=(const Packet& o) noexcept {
    Packet(o).Swap(*this);
    return *this;
  }
  Packet& operator=(Packet&& o) noexcept {
    Packet(std::move(o)).Swap(*this);
    return *this;
  }
  ~Packet() { Unref(); }
  void Swap(Packet& o) noexcept {
    std::swap(buf_, o.buf_);
    std::swap(start_, o.start_);
    std::swap(end_, o.end_);
  }

  size_t Size() const { return end_ - start_; }
  bool Empty() const { return Size() == 0; }
  std::span<const uint8_t> Bytes() const { return {Data() + start_, Size()}; }
  // Writable bytes; copies first if the buffer is shared.
  std::span<uint8_t> MutableBytes();

  // Grows the window by n bytes at the front / back and returns them for
  // writing (contents unspecified).
  std::span<uint8_t> Prepend(size_t n);
  std::span<uint8_t> Append(size_t n);
  // Shrinks the window; never copies. Throws std::out_of_range if n > Size().
  void RemoveFront(size_t n);
  void RemoveBack(size_t n);

  uint64_t Uid() const { return buf_ != nullptr ? buf_->uid : 0; }
  void SetUid(uint64_t uid);

  template <class T>
  bool AddTag(const T& tag) {
    return MutableHeader().tags.Set(tag);
  }
  template <class T>
  std::optional<T> GetTag() const {
    return buf_ != nullptr ? buf_->tags.Get<T>() : std::nullopt;
  }
  template <class T>
  bool RemoveTag() {
    return buf_ != nullptr && MutableHeader().tags.Remove<T>();
  }

  // Holders of the underlying buffer (1 = unshared, 0 = no buffer).
  uint32_t UseCount() const { return buf_ != nullptr ? buf_->refs : 0; }
  size_t Headroom() const { return start_; }
  size_t Tailroom() const { return buf_ != nullptr ? buf_->capacity - end_ : 0; }

 private:
  struct Buffer {
    uint32_t refs;
    uint32_t capacity;
    uint64_t uid;
    TagList tags;
    // bytes follow
  };
  static Buffer* Allocate(uint32_t capacity);
  static uint8_t* DataOf(Buffer* b) { return reinterpret_cast<uint8_t*>(b + 1); }
  const uint8_t* Data() const { return reinterpret_cast<const uint8_t*>(buf_ + 1); }
  uint8_t* Data() { return DataOf(buf_); }
  void Ref() {
    if (buf_ != nullptr) ++buf_->refs;
  }
  void Unref();
  // Copies the window into a fresh unshared buffer with at least the given room.
  void Reallocate(size_t headroom, size_t tailroom);
  Buffer& MutableHeader();

  Buffer* buf_ = nullptr;
  uint32_t start_ = 0;
  uint32_t end_ = 0;
};

}  // namespace swarmnet
