#pragma once
// Deterministic, heap-free stand-ins for the node's ports: a manual clock and
// a fixed-capacity datagram queue. A MemoryTransport sends into any
// DatagramSink (another queue, a test hub) and receives from its own inbox;
// waiting on an empty inbox advances the manual clock instead of sleeping.

#include <array>
#include <cstddef>
#include <cstdint>

#include "coop/node/ports.hpp"
#include "coop/wire/messages.hpp"

namespace coop::node {

class ManualClock final : public Clock {
 public:
  std::int64_t nowNs() const override { return now_ns_; }
  void advance(std::int64_t dt_ns) { now_ns_ += dt_ns > 0 ? dt_ns : 0; }
  void set(std::int64_t t_ns) { now_ns_ = t_ns > now_ns_ ? t_ns : now_ns_; }

 private:
  std::int64_t now_ns_ = 0;
};

/// Something that takes datagrams.
class DatagramSink {
 public:
  virtual void deliver(const std::uint8_t* data, std::size_t size) = 0;

 protected:
  DatagramSink() = default;
  DatagramSink(const DatagramSink&) = default;
  DatagramSink& operator=(const DatagramSink&) = default;
  ~DatagramSink() = default;
};

/// FIFO of up to kCapacity datagrams of up to wire::kMaxDatagramBytes; when full,
/// new datagrams are dropped (and counted), as a full socket buffer would.
template <std::size_t kCapacity = 16>
class DatagramQueue final : public DatagramSink {
 public:
  void deliver(const std::uint8_t* data, std::size_t size) override {
    if (count_ == kCapacity) {
      ++overflows_;
      return;
    }
    Slot& s = slots_[(head_ + count_) % kCapacity];
    s.size = size < s.bytes.size() ? size : s.bytes.size();
    for (std::size_t i = 0; i < s.size; ++i) s.bytes[i] = data[i];
    ++count_;
  }
  /// Pops the oldest datagram into buf; returns its length (0: empty).
  std::size_t pop(std::uint8_t* buf, std::size_t capacity) {
    if (count_ == 0) return 0;
    const Slot& s = slots_[head_];
    const std::size_t n = s.size < capacity ? s.size : capacity;
    for (std::size_t i = 0; i < n; ++i) buf[i] = s.bytes[i];
    head_ = (head_ + 1) % kCapacity;
    --count_;
    return n;
  }
  std::size_t size() const { return count_; }
  std::size_t overflows() const { return overflows_; }

 private:
  struct Slot {
    std::array<std::uint8_t, wire::kMaxDatagramBytes> bytes{};
    std::size_t size = 0;
  };
  std::array<Slot, kCapacity> slots_{};
  std::size_t head_ = 0;
  std::size_t count_ = 0;
  std::size_t overflows_ = 0;
};

/// A transport that sends into a sink and receives from its own queue.
template <std::size_t kCapacity = 16>
class MemoryTransport final : public Transport {
 public:
  MemoryTransport(DatagramSink& peer, ManualClock& clock) : peer_(&peer), clock_(&clock) {}

  Status send(const std::uint8_t* data, std::size_t size) override {
    peer_->deliver(data, size);
    return Status::kOk;
  }
  std::size_t receive(std::uint8_t* buf, std::size_t capacity, std::int64_t timeout_ns) override {
    const std::size_t n = inbox_.pop(buf, capacity);
    if (n == 0) clock_->advance(timeout_ns);  // nothing will arrive: the wait runs out
    return n;
  }
  DatagramQueue<kCapacity>& inbox() { return inbox_; }

 private:
  DatagramSink* peer_;
  ManualClock* clock_;
  DatagramQueue<kCapacity> inbox_;
};

}  // namespace coop::node
