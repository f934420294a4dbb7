// The safetensors reader: any bytes are read or refused with a RuntimeError, never a crash, a
// leak or an allocation the file's size cannot back; what is read can be typed back out.
#include <cstddef>
#include <cstdint>

#include "engine/core/errors.h"
#include "engine/nn/safetensors.h"
#include "fuzz/fuzz_input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ohprl;
  try {
    const nn::SafetensorsFile file(fuzz::write_input(data, size));
    for (const std::string& name : file.names()) {
      const nn::TensorRecord& r = file.record(name);
      try {
        switch (r.dtype) {
          case nn::DType::f32:
            (void)file.f32(name, 0);
            break;
          case nn::DType::f64:
            (void)file.f64(name, 0);
            break;
          case nn::DType::i64:
            (void)file.i64(name, 0);
            break;
          case nn::DType::u8:
            break;
        }
        (void)file.f32(name, 1);  // a typed read of the wrong dtype or size must throw
      } catch (const RuntimeError&) {
      }
    }
  } catch (const RuntimeError&) {
  }
  return 0;
}
