#include "engine/hardware/ur/rtde_protocol.h"

#include <cstdio>
#include <cstring>

namespace slip::hw {
namespace {

struct TypeInfo {
  RtdeType type;
  const char* name;
  std::size_t size;
  int count;  // numbers per value
};

constexpr TypeInfo kTypes[] = {
    {RtdeType::kVector6D, "VECTOR6D", 48, 6},     {RtdeType::kVector3D, "VECTOR3D", 24, 3},
    {RtdeType::kVector6Int32, "VECTOR6INT32", 24, 6}, {RtdeType::kVector6Uint32, "VECTOR6UINT32", 24, 6},
    {RtdeType::kDouble, "DOUBLE", 8, 1},          {RtdeType::kUint64, "UINT64", 8, 1},
    {RtdeType::kUint32, "UINT32", 4, 1},          {RtdeType::kInt32, "INT32", 4, 1},
    {RtdeType::kBool, "BOOL", 1, 1},              {RtdeType::kUint8, "UINT8", 1, 1},
};

const TypeInfo& Info(RtdeType type) { return kTypes[static_cast<std::size_t>(type)]; }

const char* PackageName(RtdePackageType type) {
  switch (type) {
    case RtdePackageType::kRequestProtocolVersion: return "REQUEST_PROTOCOL_VERSION";
    case RtdePackageType::kGetUrControlVersion: return "GET_URCONTROL_VERSION";
    case RtdePackageType::kTextMessage: return "TEXT_MESSAGE";
    case RtdePackageType::kDataPackage: return "DATA_PACKAGE";
    case RtdePackageType::kSetupOutputs: return "CONTROL_PACKAGE_SETUP_OUTPUTS";
    case RtdePackageType::kSetupInputs: return "CONTROL_PACKAGE_SETUP_INPUTS";
    case RtdePackageType::kStart: return "CONTROL_PACKAGE_START";
    case RtdePackageType::kPause: return "CONTROL_PACKAGE_PAUSE";
  }
  return "?";
}

[[noreturn]] void Fail(const RtdePackage& p, const std::string& problem) {
  throw RtdeError(std::string("rtde ") + PackageName(p.type) + ": " + problem);
}

void Expect(const RtdePackage& p, RtdePackageType type) {
  if (p.type != type) {
    Fail(p, std::string("expected ") + PackageName(type));
  }
}

void ExpectSize(const RtdePackage& p, std::size_t size) {
  if (p.payload_size != size) {
    Fail(p, "payload of " + std::to_string(p.payload_size) + " bytes, expected " + std::to_string(size));
  }
}

std::string_view Text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

}  // namespace

bool IsRtdePackageType(std::uint8_t type) noexcept {
  switch (type) {
    case 'V': case 'v': case 'M': case 'U': case 'O': case 'I': case 'S': case 'P': return true;
    default: return false;
  }
}

const char* RtdeTypeName(RtdeType type) noexcept { return Info(type).name; }

std::optional<RtdeType> ParseRtdeType(std::string_view name) noexcept {
  for (const TypeInfo& t : kTypes) {
    if (name == t.name) return t.type;
  }
  return std::nullopt;
}

std::size_t RtdeTypeSize(RtdeType type) noexcept { return Info(type).size; }

// ---- re-framer ----

RtdeReframer::RtdeReframer(std::size_t max_package_size)
    : max_package_size_(max_package_size < kRtdeHeaderSize ? kRtdeHeaderSize : max_package_size),
      buffer_(2 * max_package_size_ + 4096) {}

void RtdeReframer::Compact() noexcept {
  if (begin_ == 0) return;
  std::memmove(buffer_.data(), buffer_.data() + begin_, end_ - begin_);
  end_ -= begin_;
  begin_ = 0;
}

std::uint8_t* RtdeReframer::space() noexcept {
  if (buffer_.size() - end_ < max_package_size_) Compact();
  return buffer_.data() + end_;
}

std::size_t RtdeReframer::space_size() const noexcept { return buffer_.size() - end_; }

void RtdeReframer::Commit(std::size_t n) noexcept { end_ += n > space_size() ? space_size() : n; }

std::size_t RtdeReframer::Feed(const std::uint8_t* data, std::size_t size) noexcept {
  space();
  const std::size_t n = size < space_size() ? size : space_size();
  if (n > 0) std::memcpy(buffer_.data() + end_, data, n);
  end_ += n;
  return n;
}

RtdeReframer::Next RtdeReframer::Pop(RtdePackage& out) noexcept {
  if (failed()) return Next::kError;
  const std::size_t have = end_ - begin_;
  if (have < kRtdeHeaderSize) {
    if (have == 0) begin_ = end_ = 0;
    return Next::kNeedMore;
  }
  const std::uint8_t* p = buffer_.data() + begin_;
  const std::size_t size = (std::size_t{p[0]} << 8) | p[1];
  const std::uint8_t type = p[2];
  if (size < kRtdeHeaderSize) {
    std::snprintf(error_, sizeof(error_), "rtde: package size %zu is below the 3-byte header", size);
    return Next::kError;
  }
  if (size > max_package_size_) {
    std::snprintf(error_, sizeof(error_), "rtde: package size %zu above the limit of %zu bytes", size,
                  max_package_size_);
    return Next::kError;
  }
  if (!IsRtdePackageType(type)) {
    std::snprintf(error_, sizeof(error_), "rtde: unknown package type 0x%02x", type);
    return Next::kError;
  }
  if (have < size) return Next::kNeedMore;
  out.type = static_cast<RtdePackageType>(type);
  out.payload = p + kRtdeHeaderSize;
  out.payload_size = size - kRtdeHeaderSize;
  begin_ += size;
  return Next::kPackage;
}

void RtdeReframer::Reset() noexcept {
  begin_ = end_ = 0;
  error_[0] = '\0';
}

// ---- writer / reader ----

RtdeWriter::RtdeWriter(std::vector<std::uint8_t>& out, RtdePackageType type) noexcept : out_(out) {
  out_.clear();
  out_.push_back(0);
  out_.push_back(0);
  out_.push_back(static_cast<std::uint8_t>(type));
}

void RtdeWriter::U8(std::uint8_t v) noexcept { out_.push_back(v); }
void RtdeWriter::U16(std::uint16_t v) noexcept {
  out_.push_back(static_cast<std::uint8_t>(v >> 8));
  out_.push_back(static_cast<std::uint8_t>(v));
}
void RtdeWriter::U32(std::uint32_t v) noexcept {
  for (int s = 24; s >= 0; s -= 8) out_.push_back(static_cast<std::uint8_t>(v >> s));
}
void RtdeWriter::U64(std::uint64_t v) noexcept {
  for (int s = 56; s >= 0; s -= 8) out_.push_back(static_cast<std::uint8_t>(v >> s));
}
void RtdeWriter::I32(std::int32_t v) noexcept { U32(static_cast<std::uint32_t>(v)); }
void RtdeWriter::F64(double v) noexcept {
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof(bits));
  U64(bits);
}
void RtdeWriter::Bytes(std::string_view text) noexcept { out_.insert(out_.end(), text.begin(), text.end()); }

void RtdeWriter::Value(RtdeType type, const double* v) noexcept {
  switch (type) {
    case RtdeType::kVector6D: for (int i = 0; i < 6; ++i) F64(v[i]); break;
    case RtdeType::kVector3D: for (int i = 0; i < 3; ++i) F64(v[i]); break;
    case RtdeType::kVector6Int32: for (int i = 0; i < 6; ++i) I32(static_cast<std::int32_t>(v[i])); break;
    case RtdeType::kVector6Uint32: for (int i = 0; i < 6; ++i) U32(static_cast<std::uint32_t>(v[i])); break;
    case RtdeType::kDouble: F64(v[0]); break;
    case RtdeType::kUint64: U64(static_cast<std::uint64_t>(v[0])); break;
    case RtdeType::kUint32: U32(static_cast<std::uint32_t>(v[0])); break;
    case RtdeType::kInt32: I32(static_cast<std::int32_t>(v[0])); break;
    case RtdeType::kBool: U8(v[0] != 0.0 ? 1 : 0); break;
    case RtdeType::kUint8: U8(static_cast<std::uint8_t>(v[0])); break;
  }
}

std::size_t RtdeWriter::Finish() noexcept {
  const std::size_t size = out_.size();
  if (size > 0xFFFF) return 0;
  out_[0] = static_cast<std::uint8_t>(size >> 8);
  out_[1] = static_cast<std::uint8_t>(size);
  return size;
}

bool RtdeReader::Take(std::size_t n) noexcept {
  if (!ok_ || size_ - pos_ < n) {
    ok_ = false;
    return false;
  }
  return true;
}

std::uint8_t RtdeReader::U8() noexcept {
  if (!Take(1)) return 0;
  return data_[pos_++];
}
std::uint16_t RtdeReader::U16() noexcept {
  if (!Take(2)) return 0;
  const auto v = static_cast<std::uint16_t>((data_[pos_] << 8) | data_[pos_ + 1]);
  pos_ += 2;
  return v;
}
std::uint32_t RtdeReader::U32() noexcept {
  if (!Take(4)) return 0;
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v = (v << 8) | data_[pos_++];
  return v;
}
std::uint64_t RtdeReader::U64() noexcept {
  if (!Take(8)) return 0;
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v = (v << 8) | data_[pos_++];
  return v;
}
std::int32_t RtdeReader::I32() noexcept { return static_cast<std::int32_t>(U32()); }
double RtdeReader::F64() noexcept {
  const std::uint64_t bits = U64();
  double v;
  std::memcpy(&v, &bits, sizeof(v));
  return v;
}

void RtdeReader::Value(RtdeType type, double* v) noexcept {
  switch (type) {
    case RtdeType::kVector6D: for (int i = 0; i < 6; ++i) v[i] = F64(); break;
    case RtdeType::kVector3D: for (int i = 0; i < 3; ++i) v[i] = F64(); break;
    case RtdeType::kVector6Int32: for (int i = 0; i < 6; ++i) v[i] = I32(); break;
    case RtdeType::kVector6Uint32: for (int i = 0; i < 6; ++i) v[i] = U32(); break;
    case RtdeType::kDouble: v[0] = F64(); break;
    case RtdeType::kUint64: v[0] = static_cast<double>(U64()); break;
    case RtdeType::kUint32: v[0] = U32(); break;
    case RtdeType::kInt32: v[0] = I32(); break;
    case RtdeType::kBool: v[0] = U8() != 0 ? 1.0 : 0.0; break;
    case RtdeType::kUint8: v[0] = U8(); break;
  }
}

std::string_view RtdeReader::Rest() noexcept {
  if (!ok_) return {};
  const std::string_view rest = Text(data_ + pos_, size_ - pos_);
  pos_ = size_;
  return rest;
}

// ---- names ----

std::vector<std::string> SplitRtdeNames(std::string_view text, const char* what) {
  std::vector<std::string> names;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = text.find(',', start);
    const std::size_t end = comma == std::string_view::npos ? text.size() : comma;
    const std::string_view name = text.substr(start, end - start);
    const bool last = comma == std::string_view::npos;
    if (name.empty()) {
      if (last && !names.empty()) break;
      throw RtdeError(std::string("rtde ") + what + ": empty name in the list");
    }
    for (char c : name) {
      if (static_cast<unsigned char>(c) < 0x21 || static_cast<unsigned char>(c) > 0x7e) {
        throw RtdeError(std::string("rtde ") + what + ": a name holds a non-printable byte");
      }
    }
    names.emplace_back(name);
    if (last) break;
    start = comma + 1;
  }
  return names;
}

std::string JoinRtdeNames(const std::vector<std::string>& names) {
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) text += ',';
    text += names[i];
  }
  return text;
}

std::size_t RtdeRecipe::values_size() const noexcept {
  std::size_t size = 0;
  for (RtdeType t : types) size += RtdeTypeSize(t);
  return size;
}

// ---- encoders ----

void EncodeRequestProtocolVersion(std::vector<std::uint8_t>& out, std::uint16_t version) {
  RtdeWriter w(out, RtdePackageType::kRequestProtocolVersion);
  w.U16(version);
  w.Finish();
}

void EncodeGetUrControlVersion(std::vector<std::uint8_t>& out) { EncodeEmpty(out, RtdePackageType::kGetUrControlVersion); }

void EncodeAccepted(std::vector<std::uint8_t>& out, RtdePackageType type, bool accepted) {
  RtdeWriter w(out, type);
  w.U8(accepted ? 1 : 0);
  w.Finish();
}

void EncodeControllerVersion(std::vector<std::uint8_t>& out, const RtdeControllerVersion& v) {
  RtdeWriter w(out, RtdePackageType::kGetUrControlVersion);
  w.U32(v.major);
  w.U32(v.minor);
  w.U32(v.bugfix);
  w.U32(v.build);
  w.Finish();
}

void EncodeTextMessage(std::vector<std::uint8_t>& out, const RtdeTextMessage& m) {
  RtdeWriter w(out, RtdePackageType::kTextMessage);
  const std::string_view msg = std::string_view(m.message).substr(0, 255);
  const std::string_view src = std::string_view(m.source).substr(0, 255);
  w.U8(static_cast<std::uint8_t>(msg.size()));
  w.Bytes(msg);
  w.U8(static_cast<std::uint8_t>(src.size()));
  w.Bytes(src);
  w.U8(m.level);
  w.Finish();
}

void EncodeTextMessageV1(std::vector<std::uint8_t>& out, const RtdeTextMessage& m) {
  RtdeWriter w(out, RtdePackageType::kTextMessage);
  w.U8(m.level);
  w.Bytes(m.message);
  w.Finish();
}

void EncodeSetupOutputs(std::vector<std::uint8_t>& out, int protocol, const RtdeSetupOutputs& request) {
  RtdeWriter w(out, RtdePackageType::kSetupOutputs);
  if (protocol >= 2) w.F64(request.frequency_hz);
  w.Bytes(JoinRtdeNames(request.names));
  w.Finish();
}

void EncodeSetupInputs(std::vector<std::uint8_t>& out, const std::vector<std::string>& names) {
  RtdeWriter w(out, RtdePackageType::kSetupInputs);
  w.Bytes(JoinRtdeNames(names));
  w.Finish();
}

void EncodeSetupReply(std::vector<std::uint8_t>& out, RtdePackageType type, bool with_id, const RtdeSetupReply& reply) {
  RtdeWriter w(out, type);
  if (with_id) w.U8(reply.recipe_id);
  w.Bytes(JoinRtdeNames(reply.types));
  w.Finish();
}

void EncodeEmpty(std::vector<std::uint8_t>& out, RtdePackageType type) {
  RtdeWriter w(out, type);
  w.Finish();
}

// ---- decoders ----

std::uint16_t DecodeRequestProtocolVersion(const RtdePackage& p) {
  Expect(p, RtdePackageType::kRequestProtocolVersion);
  ExpectSize(p, 2);
  RtdeReader r(p.payload, p.payload_size);
  return r.U16();
}

bool DecodeAccepted(const RtdePackage& p) {
  ExpectSize(p, 1);
  return p.payload[0] != 0;
}

RtdeControllerVersion DecodeControllerVersion(const RtdePackage& p) {
  Expect(p, RtdePackageType::kGetUrControlVersion);
  ExpectSize(p, 16);
  RtdeReader r(p.payload, p.payload_size);
  RtdeControllerVersion v;
  v.major = r.U32();
  v.minor = r.U32();
  v.bugfix = r.U32();
  v.build = r.U32();
  return v;
}

RtdeTextMessage DecodeTextMessage(const RtdePackage& p, bool v1_from_robot) {
  Expect(p, RtdePackageType::kTextMessage);
  RtdeReader r(p.payload, p.payload_size);
  RtdeTextMessage m;
  if (v1_from_robot) {
    m.level = r.U8();
    if (!r.ok()) Fail(p, "empty payload");
    m.message = std::string(r.Rest());
    return m;
  }
  const std::size_t msg_len = r.U8();
  if (!r.ok() || r.left() < msg_len) Fail(p, "message length beyond the payload");
  m.message.assign(reinterpret_cast<const char*>(p.payload) + 1, msg_len);
  RtdeReader rest(p.payload + 1 + msg_len, p.payload_size - 1 - msg_len);
  const std::size_t src_len = rest.U8();
  if (!rest.ok() || rest.left() != src_len + 1) Fail(p, "source length or level does not fit the payload");
  m.source.assign(reinterpret_cast<const char*>(p.payload) + 2 + msg_len, src_len);
  m.level = p.payload[p.payload_size - 1];
  return m;
}

RtdeSetupOutputs DecodeSetupOutputs(const RtdePackage& p, int protocol) {
  Expect(p, RtdePackageType::kSetupOutputs);
  RtdeReader r(p.payload, p.payload_size);
  RtdeSetupOutputs request;
  if (protocol >= 2) {
    request.frequency_hz = r.F64();
    if (!r.ok()) Fail(p, "payload shorter than the 8-byte frequency");
  }
  request.names = SplitRtdeNames(r.Rest(), "CONTROL_PACKAGE_SETUP_OUTPUTS");
  return request;
}

std::vector<std::string> DecodeSetupInputs(const RtdePackage& p) {
  Expect(p, RtdePackageType::kSetupInputs);
  return SplitRtdeNames(Text(p.payload, p.payload_size), "CONTROL_PACKAGE_SETUP_INPUTS");
}

RtdeSetupReply DecodeSetupReply(const RtdePackage& p, bool with_id) {
  if (p.type != RtdePackageType::kSetupOutputs && p.type != RtdePackageType::kSetupInputs) {
    Fail(p, "expected a setup reply");
  }
  RtdeReader r(p.payload, p.payload_size);
  RtdeSetupReply reply;
  if (with_id) {
    reply.recipe_id = r.U8();
    if (!r.ok()) Fail(p, "empty reply (no recipe id)");
  }
  reply.types = SplitRtdeNames(r.Rest(), PackageName(p.type));
  return reply;
}

}  // namespace slip::hw
