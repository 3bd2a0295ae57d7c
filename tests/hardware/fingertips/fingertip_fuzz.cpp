// libFuzzer target: the fingertips' packet stream (re-framer with and without the crc8 check,
// record parser, data-set assembler) on any bytes. The first byte picks the chunk size. Aborts
// when a packet or record breaks the protocol's limits.
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "engine/hardware/fingertips/fingertip_protocol.h"

namespace {

void Check(bool ok) {
  if (!ok) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace slip::hw;
  if (size == 0) return 0;
  const std::size_t chunk = 1 + data[0] % 64;
  ++data;
  --size;
  for (bool check_crc : {false, true}) {
    FingertipReframer reframer(check_crc);
    FingertipSetAssembler assembler;
    std::size_t packets = 0, errors = 0, packet_bytes = 0;
    for (std::size_t i = 0; i < size; i += chunk) {
      const std::size_t n = size - i < chunk ? size - i : chunk;
      reframer.Feed(
          data + i, n,
          [&](const FingertipPacket& p) {
            Check(p.length <= kFingertipMaxData);
            if (check_crc) {
              std::uint8_t body[2 + kFingertipMaxData] = {p.command, p.length};
              for (std::size_t k = 0; k < p.length; ++k) body[2 + k] = p.data[k];
              Check(FingertipCrc8(body, 2u + p.length) == p.crc8);
            }
            ++packets;
            packet_bytes += kFingertipHeaderBytes + p.length;
            FingertipRecords records;
            std::uint8_t bad = 0;
            const FingertipRecordError e = ParseFingertipRecords(p, records, &bad);
            Check(FingertipRecordErrorName(e) != nullptr);
            const bool complete = assembler.Apply(records);
            Check(!complete || records.closes_set());
          },
          [&](FingertipFrameEvent e) {
            Check(e == FingertipFrameEvent::kBadLength || e == FingertipFrameEvent::kBadCrc);
            Check(check_crc || e != FingertipFrameEvent::kBadCrc);
            ++errors;
          });
    }
    Check(packet_bytes <= size);
    (void)errors;
  }
  return 0;
}
