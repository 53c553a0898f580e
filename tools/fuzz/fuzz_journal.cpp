// libFuzzer harness `journal` (tools/fuzz.sh journal SECONDS): fuzz::feed_journal in fuzz_entries.hpp.
#include "bubbledem/error.hpp"
#include "fuzz_entries.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  fuzz::quiet();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    fuzz::feed_journal(fuzz::as_text(data, size));
  } catch (const bubbledem::InputError&) {  // the expected answer to bad input
  }
  return 0;
}
