#pragma once
// RTDE (UR Real-Time Data Exchange, TCP 30004) as bytes, no sockets: package framing, a re-framer for
// any chunking of the stream, and the encoders/decoders of every package type, both directions.
//
// Every package: uint16 size (header included), uint8 type, payload; all big-endian. Setup decoders
// throw RtdeError (one line); the data-package path (RtdeWriter/RtdeReader on a recipe) does not throw
// or allocate.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/hardware/hardware_links.h"

namespace slip::hw {

/// Bytes that are not RTDE, or an RTDE exchange out of protocol. One line.
class RtdeError : public HardwareError {
 public:
  using HardwareError::HardwareError;
};

enum class RtdePackageType : std::uint8_t {
  kRequestProtocolVersion = 'V',
  kGetUrControlVersion = 'v',
  kTextMessage = 'M',
  kDataPackage = 'U',
  kSetupOutputs = 'O',
  kSetupInputs = 'I',
  kStart = 'S',
  kPause = 'P',
};

inline constexpr std::size_t kRtdeHeaderSize = 3;
/// The largest package the re-framer accepts by default [bytes] (the guide caps one setup's name list at
/// 2048 bytes; a data package of a large recipe stays well below this).
inline constexpr std::size_t kRtdeDefaultMaxPackageSize = 16384;

bool IsRtdePackageType(std::uint8_t type) noexcept;

/// The ten RTDE value types.
enum class RtdeType : std::uint8_t {
  kVector6D, kVector3D, kVector6Int32, kVector6Uint32, kDouble, kUint64, kUint32, kInt32, kBool, kUint8,
};

const char* RtdeTypeName(RtdeType type) noexcept;
std::optional<RtdeType> ParseRtdeType(std::string_view name) noexcept;
/// Wire size of one value [bytes].
std::size_t RtdeTypeSize(RtdeType type) noexcept;

/// What a setup reply says in place of a type.
inline constexpr std::string_view kRtdeNotFound = "NOT_FOUND";
inline constexpr std::string_view kRtdeInUse = "IN_USE";

/// One package as it came off the wire: its type and a view of its payload.
struct RtdePackage {
  RtdePackageType type = RtdePackageType::kDataPackage;
  const std::uint8_t* payload = nullptr;
  std::size_t payload_size = 0;
};

/// Re-frames a byte stream into packages: any chunking (short reads, several packages in one read, a
/// package split across reads). A bad header (size < 3, size above the limit, unknown type) puts it in a
/// failed state (the stream cannot be resynchronised) with error() saying why. Allocation-free after
/// construction.
class RtdeReframer {
 public:
  explicit RtdeReframer(std::size_t max_package_size = kRtdeDefaultMaxPackageSize);

  /// Where to put incoming bytes (e.g. straight from recv), and how many fit; then Commit(n).
  std::uint8_t* space() noexcept;
  std::size_t space_size() const noexcept;
  void Commit(std::size_t n) noexcept;
  /// Copies in up to `size` bytes; returns how many it took (less when the buffer is full: Pop first).
  std::size_t Feed(const std::uint8_t* data, std::size_t size) noexcept;

  enum class Next { kPackage, kNeedMore, kError };
  /// The next complete package, kNeedMore, or kError. The payload stays valid until the next
  /// space(), Feed() or Reset() (later Pops do not move it).
  Next Pop(RtdePackage& out) noexcept;
  void Reset() noexcept;

  bool failed() const noexcept { return error_[0] != '\0'; }
  const char* error() const noexcept { return error_; }
  std::size_t buffered() const noexcept { return end_ - begin_; }

 private:
  void Compact() noexcept;

  std::size_t max_package_size_;
  std::vector<std::uint8_t> buffer_;
  std::size_t begin_ = 0;
  std::size_t end_ = 0;
  char error_[128] = {};
};

/// Big-endian writer of one package into a caller's vector (no allocation once it has the capacity).
class RtdeWriter {
 public:
  /// Clears `out` and writes the header of a package of `type`; Finish() fills in its size.
  RtdeWriter(std::vector<std::uint8_t>& out, RtdePackageType type) noexcept;
  void U8(std::uint8_t v) noexcept;
  void U16(std::uint16_t v) noexcept;
  void U32(std::uint32_t v) noexcept;
  void U64(std::uint64_t v) noexcept;
  void I32(std::int32_t v) noexcept;
  void F64(double v) noexcept;
  void Bytes(std::string_view text) noexcept;
  /// Writes one value of `type` from up to six numbers (vectors take 3 or 6, scalars the first).
  void Value(RtdeType type, const double* values) noexcept;
  /// Sets the size field; returns the package size [bytes] (0 when it exceeds 65535).
  std::size_t Finish() noexcept;

 private:
  std::vector<std::uint8_t>& out_;
};

/// Big-endian reader over one payload; every read checks the bounds (ok() false after a short read).
class RtdeReader {
 public:
  RtdeReader(const std::uint8_t* data, std::size_t size) noexcept : data_(data), size_(size) {}
  std::uint8_t U8() noexcept;
  std::uint16_t U16() noexcept;
  std::uint32_t U32() noexcept;
  std::uint64_t U64() noexcept;
  std::int32_t I32() noexcept;
  double F64() noexcept;
  /// Reads one value of `type` into up to six numbers.
  void Value(RtdeType type, double* values) noexcept;
  std::string_view Rest() noexcept;
  std::size_t left() const noexcept { return ok_ ? size_ - pos_ : 0; }
  bool ok() const noexcept { return ok_; }

 private:
  bool Take(std::size_t n) noexcept;
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
  bool ok_ = true;
};

struct RtdeControllerVersion {
  std::uint32_t major = 0, minor = 0, bugfix = 0, build = 0;
};

/// Text message levels (UR's Python client).
enum class RtdeMessageLevel : std::uint8_t { kException = 0, kError = 1, kWarning = 2, kInfo = 3 };

struct RtdeTextMessage {
  std::string message;
  std::string source;
  std::uint8_t level = static_cast<std::uint8_t>(RtdeMessageLevel::kInfo);
};

struct RtdeSetupOutputs {
  double frequency_hz = 0.0;       ///< [Hz] v2 only (0 in v1)
  std::vector<std::string> names;
};

struct RtdeSetupReply {
  std::uint8_t recipe_id = 0;      ///< 0 in a v1 output reply (it has none)
  std::vector<std::string> types;  ///< type names, NOT_FOUND or IN_USE, in request order
};

// Encoders: each clears `out` and leaves one complete package in it.
void EncodeRequestProtocolVersion(std::vector<std::uint8_t>& out, std::uint16_t version);
void EncodeGetUrControlVersion(std::vector<std::uint8_t>& out);
/// The one-byte reply of V, S and P.
void EncodeAccepted(std::vector<std::uint8_t>& out, RtdePackageType type, bool accepted);
void EncodeControllerVersion(std::vector<std::uint8_t>& out, const RtdeControllerVersion& version);
/// v2 form (both directions), also a v1 client's form: len, message, len, source, level.
void EncodeTextMessage(std::vector<std::uint8_t>& out, const RtdeTextMessage& message);
/// v1 robot-to-client form: level, then the text to the end.
void EncodeTextMessageV1(std::vector<std::uint8_t>& out, const RtdeTextMessage& message);
void EncodeSetupOutputs(std::vector<std::uint8_t>& out, int protocol, const RtdeSetupOutputs& request);
void EncodeSetupInputs(std::vector<std::uint8_t>& out, const std::vector<std::string>& names);
/// `with_id` false only for a v1 output reply.
void EncodeSetupReply(std::vector<std::uint8_t>& out, RtdePackageType type, bool with_id, const RtdeSetupReply& reply);
void EncodeEmpty(std::vector<std::uint8_t>& out, RtdePackageType type);

// Decoders of a package's payload: throw RtdeError naming the package and the problem.
std::uint16_t DecodeRequestProtocolVersion(const RtdePackage& package);
bool DecodeAccepted(const RtdePackage& package);
RtdeControllerVersion DecodeControllerVersion(const RtdePackage& package);
/// `v1_from_robot`: the v1 robot-to-client form (level + text).
RtdeTextMessage DecodeTextMessage(const RtdePackage& package, bool v1_from_robot);
RtdeSetupOutputs DecodeSetupOutputs(const RtdePackage& package, int protocol);
std::vector<std::string> DecodeSetupInputs(const RtdePackage& package);
RtdeSetupReply DecodeSetupReply(const RtdePackage& package, bool with_id);

/// Splits a comma-separated name list; an empty last token (a trailing comma, as ur_rtde sends) is
/// dropped, any other empty name is an error.
std::vector<std::string> SplitRtdeNames(std::string_view text, const char* what);
std::string JoinRtdeNames(const std::vector<std::string>& names);

/// A recipe: the types of its fields in order, and the payload size of its data packages.
struct RtdeRecipe {
  std::uint8_t id = 0;
  std::vector<std::string> names;
  std::vector<RtdeType> types;
  /// Value bytes of one data package (without the recipe id) [bytes].
  std::size_t values_size() const noexcept;
};

}  // namespace slip::hw
