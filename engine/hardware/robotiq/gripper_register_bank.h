#pragma once
// The 2F-85's register image on the server side: what clients wrote (request bytes, Modbus
// registers 0x03E8..) and what the gripper reports (status bytes, registers 0x07D0..). The URCap
// server and the Modbus RTU server share one bank; the simulation loop reads the latest request
// and sets the status once per tick. Thread-safe; every call is noexcept and allocation-free.

#include <array>
#include <cstddef>
#include <cstdint>
#include <mutex>

#include "engine/core/robotiq_registers.h"
#include "engine/hardware/hardware_links.h"

namespace slip::hw {

/// Bytes in each of the two register blocks (8 Modbus registers, high byte first).
constexpr std::size_t kGripperBlockBytes = 16;
using GripperBlock = std::array<std::uint8_t, kGripperBlockBytes>;

class GripperRegisterBank {
 public:
  GripperRegisterBank() noexcept;

  // --- the simulation side, once per tick ---
  /// The request in effect (decoded from the request bytes).
  RobotiqGripperRequest Request() const noexcept;
  /// How many writes clients have made to the request bytes so far (a change = a new request).
  std::uint64_t request_writes() const noexcept;
  /// Sets the status the clients read; `current` is gCU [10 mA].
  void SetStatus(const RobotiqGripperStatus& status, std::uint8_t current = 0) noexcept;

  // --- the protocol side (servers) ---
  GripperBlock RequestBytes() const noexcept;
  /// Writes `size` request bytes from byte `offset`; bytes past the block are ignored.
  void WriteRequestBytes(std::size_t offset, const std::uint8_t* data, std::size_t size) noexcept;
  /// Changes the request bytes in place under the lock (a read-modify-write no other client can
  /// interleave): edit(GripperBlock&) returns true to keep the change (counted as one write).
  template <class Edit>
  bool EditRequestBytes(Edit&& edit) noexcept {
    std::lock_guard<std::mutex> lock(mutex_);
    GripperBlock next = request_;
    if (!edit(next)) return false;
    request_ = next;
    ++request_writes_;
    return true;
  }
  /// The status bytes; counts one status read.
  GripperBlock ReadStatusBytes() noexcept;
  /// Status reads served so far.
  std::uint64_t status_reads() const noexcept;

 private:
  mutable std::mutex mutex_;
  GripperBlock request_{};
  GripperBlock status_{};
  std::uint64_t request_writes_ = 0;
  std::uint64_t status_reads_ = 0;
};

}  // namespace slip::hw
