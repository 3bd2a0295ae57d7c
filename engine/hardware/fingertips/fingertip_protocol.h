#pragma once
// The Robotiq TSF-85 fingertips' USB packet protocol, pure bytes (no I/O):
//   packet  [0x9A][crc8][command][length][data: length <= 60 bytes]
//   records in a data packet: a type byte (type | finger << 2 | index), then big-endian values:
//   0x10 static 28 x u16, 0x20 dynamic i16, 0x30 accelerometer 3 x i16, 0x40 gyroscope 3 x i16,
//   0x50 magnetometer 3 x i16, 0x60 temperature i16, 0x70 timestamp u16.
// A packet with a dynamic record closes a data set (the sensor's 1 kHz sample).

#include <array>
#include <cstddef>
#include <cstdint>

#include "engine/core/tactile_frame.h"

namespace slip::hw {

constexpr std::uint8_t kFingertipStartByte = 0x9A;
constexpr std::size_t kFingertipHeaderBytes = 4;
constexpr std::size_t kFingertipMaxData = 60;
constexpr std::size_t kFingertipMaxPacket = kFingertipHeaderBytes + kFingertipMaxData;

/// Commands (host -> sensor; replies carry the same byte).
enum class FingertipCommand : std::uint8_t {
  kReadSensors = 0x61,      ///< one data set
  kAutosendSync = 0x58,     ///< 1 data byte: period [ms], 0 stops
  kAutosendAsync = 0x59,    ///< as above, unsynchronised fingers
  kEnterBootloader = 0xE2,  ///< never sent by slipsim
  kGetVersion = 0xE3,       ///< reply data: the firmware version in ASCII
};

/// Record types (the high nibble of a record's first byte).
enum class FingertipRecordType : std::uint8_t {
  kStatic = 0x10, kDynamic = 0x20, kAccelerometer = 0x30, kGyroscope = 0x40,
  kMagnetometer = 0x50, kTemperature = 0x60, kTimestamp = 0x70,
};

/// CRC-8 of `size` bytes: polynomial 0x07 (x^8 + x^2 + x + 1), initial value 0, no reflection,
/// no final xor (CRC-8/SMBUS). Taken over command, length and data.
std::uint8_t FingertipCrc8(const std::uint8_t* data, std::size_t size) noexcept;

struct FingertipPacket {
  std::uint8_t crc8 = 0;
  std::uint8_t command = 0;
  std::uint8_t length = 0;  ///< data bytes, <= 60
  std::array<std::uint8_t, kFingertipMaxData> data{};
};

/// Writes the packet (with its crc8) to `out` (room for kFingertipMaxPacket bytes); returns its
/// size, 0 when `size` exceeds 60.
std::size_t EncodeFingertipPacket(std::uint8_t command, const std::uint8_t* data, std::size_t size,
                                  std::uint8_t* out) noexcept;

/// Bytes of one encoded data set: a static packet per finger, one packet with both dynamics.
constexpr std::size_t kFingertipSetBytes =
    2 * (kFingertipHeaderBytes + 1 + 2 * kTaxelsPerPad) + kFingertipHeaderBytes + 2 * 3;

/// Bytes of one packet with both fingers' dynamic records.
constexpr std::size_t kFingertipDynamicPacketBytes = kFingertipHeaderBytes + 2 * 3;

/// Writes one packet with both fingers' dynamic records `d` [counts] (command byte `command`) to
/// `out`; returns kFingertipDynamicPacketBytes.
std::size_t EncodeFingertipDynamicPacket(const std::array<std::int16_t, kTactilePads>& d, std::uint8_t command,
                                         std::uint8_t* out) noexcept;

/// Writes the data set of `frame` (command byte `command`) to `out` (kFingertipSetBytes); returns
/// kFingertipSetBytes.
std::size_t EncodeFingertipDataSet(const TactileFrame& frame, std::uint8_t command, std::uint8_t* out) noexcept;

enum class FingertipFrameEvent : std::uint8_t {
  kNeedMore,   ///< nothing complete yet
  kPacket,     ///< packet() holds a complete packet
  kBadLength,  ///< a header declared more than 60 data bytes: dropped, resynchronising on 0x9A
  kBadCrc,     ///< a packet's crc8 was wrong (when checked): dropped, resynchronising on 0x9A
};

/// "need more", "packet", "length above 60", "bad crc8".
const char* FingertipFrameEventName(FingertipFrameEvent event) noexcept;

/// Re-frames a byte stream cut into any chunks: bytes before a start byte are skipped; after a bad
/// length or crc the search for the next packet restarts one byte after the bad one's start.
class FingertipReframer {
 public:
  explicit FingertipReframer(bool check_crc) noexcept : check_crc_(check_crc) {}

  /// Feeds `size` bytes; calls on_packet(const FingertipPacket&) per complete packet and
  /// on_error(FingertipFrameEvent) per dropped one, in stream order.
  template <class OnPacket, class OnError>
  void Feed(const std::uint8_t* data, std::size_t size, OnPacket&& on_packet, OnError&& on_error) {
    for (std::size_t i = 0; i < size; ++i) {
      Append(data[i]);
      for (FingertipFrameEvent e = Step(); e != FingertipFrameEvent::kNeedMore; e = Step()) {
        if (e == FingertipFrameEvent::kPacket) {
          on_packet(packet_);
        } else {
          on_error(e);
        }
      }
    }
  }
  /// Bytes skipped outside packets so far (noise before a start byte).
  std::uint64_t skipped_bytes() const noexcept { return skipped_; }
  void Reset() noexcept { size_ = 0; }

 private:
  void Append(std::uint8_t byte) noexcept;
  FingertipFrameEvent Step() noexcept;
  void ResyncAfterStart() noexcept;

  bool check_crc_;
  std::array<std::uint8_t, kFingertipMaxPacket> buffer_{};
  std::size_t size_ = 0;
  std::uint64_t skipped_ = 0;
  FingertipPacket packet_{};
};

/// What one data packet carried, finger by finger.
struct FingertipRecords {
  std::array<bool, kTactilePads> has_static{};
  std::array<std::array<std::uint16_t, kTaxelsPerPad>, kTactilePads> static_values{};  ///< [counts]
  std::array<bool, kTactilePads> has_dynamic{};
  std::array<std::int16_t, kTactilePads> dynamic{};  ///< [counts]
  int other_records = 0;  ///< accelerometer, gyroscope, magnetometer, temperature, timestamp (skipped)
  bool closes_set() const noexcept { return has_dynamic[0] || has_dynamic[1]; }
};

enum class FingertipRecordError : std::uint8_t {
  kNone,
  kUnknownType,  ///< a record type outside 0x10..0x70: the rest of the packet is unreadable
  kTruncated,    ///< a record runs past the packet's data
  kBadFinger,    ///< a finger index other than 0 or 1
};

/// "none", "unknown record type", "record cut short", "finger index above 1".
const char* FingertipRecordErrorName(FingertipRecordError error) noexcept;

/// Parses the records of `packet`'s data into `out` (cleared first). Stops at the first bad
/// record; the records before it stay in `out`. `bad_byte` gets the offending type byte.
FingertipRecordError ParseFingertipRecords(const FingertipPacket& packet, FingertipRecords& out,
                                           std::uint8_t* bad_byte = nullptr) noexcept;

/// Builds frames from data packets: static values hold until refreshed, a packet with a dynamic
/// record completes a frame once both fingers' static values have been seen.
class FingertipSetAssembler {
 public:
  /// Applies one packet's records; true when they completed a frame (frame() is then new).
  bool Apply(const FingertipRecords& records) noexcept;
  /// The latest state: static values (zero-order hold) and the latest dynamic values. `time` is 0.
  const TactileFrame& frame() const noexcept { return frame_; }
  void Reset() noexcept { *this = FingertipSetAssembler{}; }

 private:
  TactileFrame frame_{};
  std::array<bool, kTactilePads> seen_static_{};
};

}  // namespace slip::hw
