#include "engine/hardware/fingertips/fingertip_protocol.h"

#include <cstring>

namespace slip::hw {
namespace {

constexpr int kFingerShift = 2;

std::uint16_t BigEndian16(const std::uint8_t* p) noexcept {
  return static_cast<std::uint16_t>(p[0] << 8 | p[1]);
}

void PutBigEndian16(std::uint16_t v, std::uint8_t* p) noexcept {
  p[0] = static_cast<std::uint8_t>(v >> 8);
  p[1] = static_cast<std::uint8_t>(v & 0xFF);
}

// Value bytes after the type byte, 0 for an unknown type.
std::size_t RecordBytes(std::uint8_t type) noexcept {
  switch (static_cast<FingertipRecordType>(type)) {
    case FingertipRecordType::kStatic: return 2 * kTaxelsPerPad;
    case FingertipRecordType::kDynamic: return 2;
    case FingertipRecordType::kAccelerometer:
    case FingertipRecordType::kGyroscope:
    case FingertipRecordType::kMagnetometer: return 6;
    case FingertipRecordType::kTemperature:
    case FingertipRecordType::kTimestamp: return 2;
  }
  return 0;
}

}  // namespace

std::uint8_t FingertipCrc8(const std::uint8_t* data, std::size_t size) noexcept {
  std::uint8_t crc = 0;
  for (std::size_t i = 0; i < size; ++i) {
    crc = static_cast<std::uint8_t>(crc ^ data[i]);
    for (int bit = 0; bit < 8; ++bit) {
      crc = (crc & 0x80) ? static_cast<std::uint8_t>((crc << 1) ^ 0x07) : static_cast<std::uint8_t>(crc << 1);
    }
  }
  return crc;
}

std::size_t EncodeFingertipPacket(std::uint8_t command, const std::uint8_t* data, std::size_t size,
                                  std::uint8_t* out) noexcept {
  if (size > kFingertipMaxData) return 0;
  out[0] = kFingertipStartByte;
  out[2] = command;
  out[3] = static_cast<std::uint8_t>(size);
  if (size > 0) std::memcpy(out + kFingertipHeaderBytes, data, size);
  out[1] = FingertipCrc8(out + 2, size + 2);
  return kFingertipHeaderBytes + size;
}

std::size_t EncodeFingertipDataSet(const TactileFrame& frame, std::uint8_t command, std::uint8_t* out) noexcept {
  std::size_t n = 0;
  std::uint8_t data[kFingertipMaxData];
  for (int pad = 0; pad < kTactilePads; ++pad) {
    data[0] = static_cast<std::uint8_t>(static_cast<int>(FingertipRecordType::kStatic) | pad << kFingerShift);
    for (int t = 0; t < kTaxelsPerPad; ++t) PutBigEndian16(frame.s[static_cast<std::size_t>(pad * kTaxelsPerPad + t)], data + 1 + 2 * t);
    n += EncodeFingertipPacket(command, data, 1 + 2 * kTaxelsPerPad, out + n);
  }
  return n + EncodeFingertipDynamicPacket(frame.d, command, out + n);
}

std::size_t EncodeFingertipDynamicPacket(const std::array<std::int16_t, kTactilePads>& d, std::uint8_t command,
                                         std::uint8_t* out) noexcept {
  std::uint8_t data[2 * 3];
  for (int pad = 0; pad < kTactilePads; ++pad) {
    data[3 * pad] = static_cast<std::uint8_t>(static_cast<int>(FingertipRecordType::kDynamic) | pad << kFingerShift);
    PutBigEndian16(static_cast<std::uint16_t>(d[static_cast<std::size_t>(pad)]), data + 3 * pad + 1);
  }
  return EncodeFingertipPacket(command, data, sizeof(data), out);
}

const char* FingertipFrameEventName(FingertipFrameEvent event) noexcept {
  switch (event) {
    case FingertipFrameEvent::kNeedMore: return "need more";
    case FingertipFrameEvent::kPacket: return "packet";
    case FingertipFrameEvent::kBadLength: return "length above 60";
    case FingertipFrameEvent::kBadCrc: return "bad crc8";
  }
  return "?";
}

void FingertipReframer::Append(std::uint8_t byte) noexcept {
  if (size_ == 0 && byte != kFingertipStartByte) {
    ++skipped_;
    return;
  }
  buffer_[size_++] = byte;  // Step never leaves a complete packet buffered, so there is room
}

void FingertipReframer::ResyncAfterStart() noexcept {
  std::size_t next = 1;
  while (next < size_ && buffer_[next] != kFingertipStartByte) ++next;
  skipped_ += next;
  std::memmove(buffer_.data(), buffer_.data() + next, size_ - next);
  size_ -= next;
}

FingertipFrameEvent FingertipReframer::Step() noexcept {
  if (size_ < kFingertipHeaderBytes) return FingertipFrameEvent::kNeedMore;
  const std::size_t length = buffer_[3];
  if (length > kFingertipMaxData) {
    ResyncAfterStart();
    return FingertipFrameEvent::kBadLength;
  }
  const std::size_t total = kFingertipHeaderBytes + length;
  if (size_ < total) return FingertipFrameEvent::kNeedMore;
  if (check_crc_ && FingertipCrc8(buffer_.data() + 2, length + 2) != buffer_[1]) {
    ResyncAfterStart();
    return FingertipFrameEvent::kBadCrc;
  }
  packet_.crc8 = buffer_[1];
  packet_.command = buffer_[2];
  packet_.length = static_cast<std::uint8_t>(length);
  std::memcpy(packet_.data.data(), buffer_.data() + kFingertipHeaderBytes, length);
  size_ = 0;  // Feed steps after every byte: a packet completes on the buffer's last byte
  return FingertipFrameEvent::kPacket;
}

const char* FingertipRecordErrorName(FingertipRecordError error) noexcept {
  switch (error) {
    case FingertipRecordError::kNone: return "none";
    case FingertipRecordError::kUnknownType: return "unknown record type";
    case FingertipRecordError::kTruncated: return "record cut short";
    case FingertipRecordError::kBadFinger: return "finger index above 1";
  }
  return "?";
}

FingertipRecordError ParseFingertipRecords(const FingertipPacket& packet, FingertipRecords& out,
                                           std::uint8_t* bad_byte) noexcept {
  out = FingertipRecords{};
  const std::size_t length = packet.length <= kFingertipMaxData ? packet.length : kFingertipMaxData;
  std::size_t i = 0;
  while (i < length) {
    const std::uint8_t head = packet.data[i];
    const auto type = static_cast<std::uint8_t>(head & 0xF0);
    const int finger = head >> kFingerShift & 0x03;
    const std::size_t bytes = RecordBytes(type);
    if (bad_byte != nullptr) *bad_byte = head;
    if (bytes == 0) return FingertipRecordError::kUnknownType;
    if (i + 1 + bytes > length) return FingertipRecordError::kTruncated;
    if (finger >= kTactilePads) return FingertipRecordError::kBadFinger;
    const std::uint8_t* v = packet.data.data() + i + 1;
    const auto f = static_cast<std::size_t>(finger);
    switch (static_cast<FingertipRecordType>(type)) {
      case FingertipRecordType::kStatic:
        out.has_static[f] = true;
        for (int t = 0; t < kTaxelsPerPad; ++t) out.static_values[f][static_cast<std::size_t>(t)] = BigEndian16(v + 2 * t);
        break;
      case FingertipRecordType::kDynamic:
        out.has_dynamic[f] = true;
        out.dynamic[f] = static_cast<std::int16_t>(BigEndian16(v));
        break;
      default:
        ++out.other_records;
        break;
    }
    i += 1 + bytes;
  }
  return FingertipRecordError::kNone;
}

bool FingertipSetAssembler::Apply(const FingertipRecords& records) noexcept {
  for (std::size_t f = 0; f < static_cast<std::size_t>(kTactilePads); ++f) {
    if (records.has_static[f]) {
      seen_static_[f] = true;
      std::memcpy(frame_.s.data() + f * kTaxelsPerPad, records.static_values[f].data(),
                  sizeof(std::uint16_t) * kTaxelsPerPad);
    }
    if (records.has_dynamic[f]) frame_.d[f] = records.dynamic[f];
  }
  return records.closes_set() && seen_static_[0] && seen_static_[1];
}

}  // namespace slip::hw
