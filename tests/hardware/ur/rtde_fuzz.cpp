// libFuzzer target for the RTDE re-framer and every decoder: any bytes, any chunking, never a crash,
// and what decodes re-encodes to the same meaning. Built as a fuzzer only with clang
// -fsanitize=fuzzer; rtde_fuzz_test.cpp runs the same function over a seeded corpus.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "engine/hardware/ur/rtde_field_table.h"
#include "engine/hardware/ur/rtde_protocol.h"

namespace {

using slip::hw::RtdePackage;
using slip::hw::RtdePackageType;

void Require(bool ok) {
  if (!ok) std::abort();
}

void Decode(const RtdePackage& p, int protocol) {
  using namespace slip::hw;
  std::vector<std::uint8_t> out;
  try {
    switch (p.type) {
      case RtdePackageType::kRequestProtocolVersion:
        if (p.payload_size == 1) {
          DecodeAccepted(p);
        } else {
          const std::uint16_t v = DecodeRequestProtocolVersion(p);
          EncodeRequestProtocolVersion(out, v);
          Require(out.size() == 5 && out[3] == p.payload[0] && out[4] == p.payload[1]);
        }
        break;
      case RtdePackageType::kGetUrControlVersion:
        if (p.payload_size > 0) {
          const RtdeControllerVersion v = DecodeControllerVersion(p);
          EncodeControllerVersion(out, v);
          Require(out.size() == 19 && std::equal(out.begin() + 3, out.end(), p.payload));
        }
        break;
      case RtdePackageType::kTextMessage: {
        const RtdeTextMessage m = DecodeTextMessage(p, protocol == 1);
        if (protocol != 1) {
          EncodeTextMessage(out, m);
          Require(out.size() == p.payload_size + 3 && std::equal(out.begin() + 3, out.end(), p.payload));
        }
        break;
      }
      case RtdePackageType::kSetupOutputs: {
        const RtdeSetupOutputs o = DecodeSetupOutputs(p, protocol);
        for (const auto& name : o.names) LookupRtdeField(name);
        EncodeSetupOutputs(out, protocol, o);
        const RtdePackage again{p.type, out.data() + 3, out.size() - 3};
        Require(DecodeSetupOutputs(again, protocol).names == o.names);
        DecodeSetupReply(p, protocol >= 2);
        break;
      }
      case RtdePackageType::kSetupInputs: {
        const std::vector<std::string> names = DecodeSetupInputs(p);
        for (const auto& name : names) ParseRtdeRegister(name);
        const RtdeSetupReply reply = DecodeSetupReply(p, true);
        for (const auto& type : reply.types) ParseRtdeType(type);
        break;
      }
      case RtdePackageType::kStart:
      case RtdePackageType::kPause:
        if (p.payload_size == 1) DecodeAccepted(p);
        break;
      case RtdePackageType::kDataPackage: {
        // the bridge's output recipe and an input recipe of every type
        static const RtdeType kTypes[] = {RtdeType::kDouble, RtdeType::kVector6D, RtdeType::kVector6D,
                                          RtdeType::kVector6D, RtdeType::kVector6D, RtdeType::kInt32,
                                          RtdeType::kInt32, RtdeType::kUint32, RtdeType::kDouble,
                                          RtdeType::kInt32, RtdeType::kVector3D, RtdeType::kVector6Int32,
                                          RtdeType::kVector6Uint32, RtdeType::kUint64, RtdeType::kBool,
                                          RtdeType::kUint8};
        RtdeReader r(p.payload, p.payload_size);
        if (protocol >= 2) r.U8();
        double v[6];
        for (RtdeType t : kTypes) r.Value(t, v);
        Require(r.ok() || r.left() == 0);
        break;
      }
    }
  } catch (const RtdeError&) {
    // a clear one-line error is the expected answer to bad bytes
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  // first byte: protocol (bit 0), chunk size (bits 1..7, 0 = all at once), a small buffer limit (bit 7)
  const int protocol = (data[0] & 1) ? 2 : 1;
  const std::size_t chunk = (data[0] >> 1) & 0x3F;
  slip::hw::RtdeReframer reframer((data[0] & 0x80) ? 64 : slip::hw::kRtdeDefaultMaxPackageSize);
  std::size_t pos = 1;
  while (pos < size) {
    const std::size_t want = chunk == 0 ? size - pos : std::min(chunk, size - pos);
    const std::size_t took = reframer.Feed(data + pos, want);
    pos += took;
    RtdePackage p;
    slip::hw::RtdeReframer::Next next;
    while ((next = reframer.Pop(p)) == slip::hw::RtdeReframer::Next::kPackage) {
      Require(p.payload_size + 3 <= 0xFFFF);
      Decode(p, protocol);
    }
    if (next == slip::hw::RtdeReframer::Next::kError) {
      Require(reframer.failed() && reframer.error()[0] != '\0');
      break;
    }
    if (took == 0) Require(false);  // after popping everything the buffer always has room
  }
  return 0;
}
