// The robot protocol's decoder: any bytes are decoded or refused with a ProtocolError, never a
// crash, a leak or a read past the input; what decodes encodes again to a message that decodes
// to the same type.
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "bridge/robot_protocol.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ohprl::bridge;
  try {
    const Message m = decode(data, size);
    const Message again = decode(encode(m));
    if (again.index() != m.index()) std::abort();
  } catch (const ProtocolError&) {
  }
  return 0;
}
