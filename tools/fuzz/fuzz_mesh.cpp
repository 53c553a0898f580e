// libFuzzer harness `mesh` (tools/fuzz.sh mesh SECONDS): fuzz::feed_mesh in fuzz_entries.hpp.
#include "bubbledem/error.hpp"
#include "fuzz_entries.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  fuzz::quiet();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    fuzz::feed_mesh(fuzz::as_text(data, size));
  } catch (const bubbledem::InputError&) {  // the expected answer to bad input
  }
  return 0;
}
