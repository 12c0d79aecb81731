// libFuzzer entry point (clang -fsanitize=fuzzer): CLUSTERLAB_LIBFUZZER=ON.
#include "fuzz_api.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  nvcluster::fuzz::fuzzOne(data, size);
  return 0;
}
