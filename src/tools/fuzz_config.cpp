// libFuzzer harness of the config loader: YAML text in, a config or a clean ConfigError out. Built and run by
// scripts/fuzz_config.sh (clang, -fsanitize=fuzzer,address,undefined); not part of the catkin build.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_config_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  snake_ddqn::fuzzConfigText(std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}
